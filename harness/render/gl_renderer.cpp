// The Renderer on any GL 3.3 core context (OSMesa or EGL, gl_context.h): the
// cube in a VAO, programs compiled once per pair of sources, uniforms, draws into
// an RGBA32F + DEPTH24 framebuffer object and a float readback. Every GL call
// goes through the GlFunctions table (gl_functions.h) loaded from the context.
#include "render/gl_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include "core/elapsed.h"
#include "core/rule_ids.h"
#include "render/cube_mesh.h"
#include "render/gl_functions.h"
#include "render/gl_program.h"

namespace sc {
namespace {

struct Program {
  GLuint id = 0;
  std::map<std::string, GLint> locations;
};

class GlRenderer final : public Renderer {
 public:
  explicit GlRenderer(std::unique_ptr<GlContext> ctx) : ctx_(std::move(ctx)) {}

  bool init(std::string& error) {
    if (!ctx_->make_current(error) || !load_gl_functions(*ctx_, gl_, error)) return false;
    gl_.GenVertexArrays(1, &vao_);
    gl_.BindVertexArray(vao_);
    gl_.GenBuffers(1, &vbo_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    const auto& v = cube_vertices();
    gl_.BufferData(GL_ARRAY_BUFFER, sizeof(float) * v.size(), v.data(), GL_STATIC_DRAW);
    const GLsizei stride = kCubeFloatsPerVertex * sizeof(float);
    for (const CubeAttribute& a : kCubeAttributes) {
      gl_.VertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(a.offset * sizeof(float)));
      gl_.EnableVertexAttribArray(a.location);
    }
    // Read back what the shader wrote, NaN and values outside [0,1] included.
    gl_.ClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
    description_ = std::string(reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER))) + "; " +
                   reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
    facts_.backend = ctx_->backend();
    facts_.fingerprint = description_;
    gl_.GetIntegerv(GL_MAJOR_VERSION, &facts_.gl_major);
    gl_.GetIntegerv(GL_MINOR_VERSION, &facts_.gl_minor);
    GLint n = 0;
    gl_.GetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i)
      facts_.extensions.emplace_back(reinterpret_cast<const char*>(gl_.GetStringi(GL_EXTENSIONS, i)));
    return gl_.GetError() == GL_NO_ERROR || (error = "GL error during set-up", false);
  }

  ProgramBuild build(const ShaderSource& vs, const ShaderSource& fs) override {
    std::string key = vs.text + '\0' + fs.text;
    auto hit = builds_.find(key);
    if (hit != builds_.end()) return hit->second;
    ProgramBuild out;
    std::string error;
    if (!ctx_->make_current(error)) {
      out.status = ProgramBuild::Status::compile_error;
      out.diagnostics.push_back(make_error(fs.path, 0, 0, rule_id::kCompile, "no GL context: " + error));
      return out;  // not cached: a later call may find the context again
    }
    out = compile_and_link(vs, fs);
    builds_.emplace(std::move(key), out);
    return out;
  }

  RenderOutput render(const FrameSpec& frame) override {
    RenderOutput out;
    auto t0 = std::chrono::steady_clock::now();
    if (!ctx_->make_current(out.error)) return out;
    if (!bind_target(frame.width, frame.height, out.error)) return out;
    gl_.Viewport(0, 0, frame.width, frame.height);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_CULL_FACE);
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LESS);
    gl_.ClearColor(frame.clear[0], frame.clear[1], frame.clear[2], frame.clear[3]);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl_.BindVertexArray(vao_);
    for (const Draw& d : frame.draws) {
      if (d.program < 0 || d.program >= static_cast<int>(programs_.size())) {
        out.error = "internal: draw names an unknown program";
        return out;
      }
      const Program& p = programs_[d.program];
      gl_.UseProgram(p.id);
      for (const UniformSetting& s : d.uniforms) apply(p, s);
      for (const TextureBinding& t : d.textures)
        if (!bind_texture(t, out.error)) return out;
      gl_.DrawArrays(GL_TRIANGLES, 0, kCubeVertexCount);
    }
    gl_.Finish();
    out.draw_ms = ms_since(t0);
    GLenum err = gl_.GetError();
    if (err != GL_NO_ERROR) {
      out.error = "GL error 0x" + hex(err) + " while drawing";
      return out;
    }
    auto t1 = std::chrono::steady_clock::now();
    out.image.width = frame.width;
    out.image.height = frame.height;
    out.image.channels = 4;
    out.image.pixels.resize(static_cast<size_t>(frame.width) * frame.height * 4);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, frame.width, frame.height, GL_RGBA, GL_FLOAT, out.image.pixels.data());
    // GL's first row is the bottom one; images are stored top row first. Flipped in
    // place: a second 1 MB buffer per case costs more than the read itself.
    const size_t stride = static_cast<size_t>(frame.width) * 4;
    float* px = out.image.pixels.data();
    for (int y = 0; y < frame.height / 2; ++y)
      std::swap_ranges(px + y * stride, px + (y + 1) * stride, px + (frame.height - 1 - y) * stride);
    out.readback_ms = ms_since(t1);
    out.ok = true;
    return out;
  }

  std::string describe() const override { return description_; }
  RendererFacts facts() const override { return facts_; }

 private:
  static std::string hex(unsigned v) {
    char buf[16];
    std::snprintf(buf, sizeof(buf), "%04x", v);
    return buf;
  }

  bool bind_target(int w, int h, std::string& error) {
    if (fbo_ && w == fbo_w_ && h == fbo_h_) {
      gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
      return true;
    }
    if (fbo_) {
      gl_.DeleteFramebuffers(1, &fbo_);
      gl_.DeleteRenderbuffers(1, &color_);
      gl_.DeleteRenderbuffers(1, &depth_);
    }
    gl_.GenFramebuffers(1, &fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.GenRenderbuffers(1, &color_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, color_);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, w, h);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    gl_.GenRenderbuffers(1, &depth_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, depth_);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      error = "framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " is incomplete (0x" + hex(status) + ")";
      gl_.DeleteFramebuffers(1, &fbo_);
      fbo_ = 0;
      return false;
    }
    fbo_w_ = w;
    fbo_h_ = h;
    return true;
  }

  ProgramBuild compile_and_link(const ShaderSource& vs, const ShaderSource& fs) {
    ProgramBuild out;
    GlProgramBuild b = build_glsl_program(gl_, vs, fs, rule_id::kCompile, rule_id::kLink, true);
    out.diagnostics = std::move(b.diagnostics);
    if (!b.program) {
      out.status = b.compiled ? ProgramBuild::Status::link_error : ProgramBuild::Status::compile_error;
      return out;
    }
    const GLuint prog = b.program;
    // Mesa's disk cache skips compiling a program it has seen, and with it the
    // warnings: keep them only for failed builds (never cached), so a case's output
    // is the same on every run. The linter reports such findings deterministically.
    out.diagnostics.erase(std::remove_if(out.diagnostics.begin(), out.diagnostics.end(),
                                         [](const Diagnostic& d) { return d.severity != Severity::error; }),
                          out.diagnostics.end());
    Program p;
    p.id = prog;
    GLint count = 0;
    gl_.GetProgramiv(prog, GL_ACTIVE_UNIFORMS, &count);
    for (GLint i = 0; i < count; ++i) {
      char name[512];
      GLsizei len = 0;
      GLint size = 0;
      GLenum type = 0;
      gl_.GetActiveUniform(prog, i, sizeof(name), &len, &size, &type, name);
      std::string n(name, len);
      GLint loc = gl_.GetUniformLocation(prog, n.c_str());
      if (loc < 0 || n.compare(0, 3, "gl_") == 0) continue;  // block members, built-ins
      p.locations[n] = loc;
      out.uniforms.push_back(ActiveUniform{n, glsl::type_from_gl_enum(type), size});
    }
    GLint inputs = 0;
    gl_.GetProgramiv(prog, GL_ACTIVE_ATTRIBUTES, &inputs);
    for (GLint i = 0; i < inputs; ++i) {
      char name[512];
      GLsizei len = 0;
      GLint size = 0;
      GLenum type = 0;
      gl_.GetActiveAttrib(prog, static_cast<GLuint>(i), sizeof(name), &len, &size, &type, name);
      std::string n(name, static_cast<size_t>(len));
      if (n.compare(0, 3, "gl_") == 0) continue;
      out.attributes.push_back(ActiveAttribute{n, gl_.GetAttribLocation(prog, n.c_str())});
    }
    out.id = static_cast<int>(programs_.size());
    programs_.push_back(std::move(p));
    return out;
  }

  void apply(const Program& p, const UniformSetting& s) {
    auto it = p.locations.find(s.name);
    if (it == p.locations.end()) return;
    GLint loc = it->second;
    const GLsizei n = s.count;
    switch (s.type.base) {
      case glsl::BaseType::float_: {
        std::vector<float> f(s.values.begin(), s.values.end());
        if (s.type.is_matrix()) {
          if (s.type.cols == 2) gl_.UniformMatrix2fv(loc, n, GL_FALSE, f.data());
          if (s.type.cols == 3) gl_.UniformMatrix3fv(loc, n, GL_FALSE, f.data());
          if (s.type.cols == 4) gl_.UniformMatrix4fv(loc, n, GL_FALSE, f.data());
        } else {
          if (s.type.rows == 1) gl_.Uniform1fv(loc, n, f.data());
          if (s.type.rows == 2) gl_.Uniform2fv(loc, n, f.data());
          if (s.type.rows == 3) gl_.Uniform3fv(loc, n, f.data());
          if (s.type.rows == 4) gl_.Uniform4fv(loc, n, f.data());
        }
        break;
      }
      case glsl::BaseType::int_:
      case glsl::BaseType::sampler:  // the texture unit
      case glsl::BaseType::bool_: {
        std::vector<GLint> iv(s.values.begin(), s.values.end());
        if (s.type.rows == 1) gl_.Uniform1iv(loc, n, iv.data());
        if (s.type.rows == 2) gl_.Uniform2iv(loc, n, iv.data());
        if (s.type.rows == 3) gl_.Uniform3iv(loc, n, iv.data());
        if (s.type.rows == 4) gl_.Uniform4iv(loc, n, iv.data());
        break;
      }
      case glsl::BaseType::uint_: {
        std::vector<GLuint> uv(s.values.begin(), s.values.end());
        if (s.type.rows == 1) gl_.Uniform1uiv(loc, n, uv.data());
        if (s.type.rows == 2) gl_.Uniform2uiv(loc, n, uv.data());
        if (s.type.rows == 3) gl_.Uniform3uiv(loc, n, uv.data());
        if (s.type.rows == 4) gl_.Uniform4uiv(loc, n, uv.data());
        break;
      }
      default:  // not settable from a case (uniform_binder.h: case_settable)
        break;
    }
  }

  // Uploaded once per distinct content (TextureImage::key); the sampler state is
  // set on every draw, since two cases may read one texture differently.
  struct Texture {
    GLuint id = 0;
    bool has_mipmaps = false;
  };

  static GLint gl_wrap(TextureWrap w) {
    switch (w) {
      case TextureWrap::repeat: return GL_REPEAT;
      case TextureWrap::clamp_to_edge: return GL_CLAMP_TO_EDGE;
      case TextureWrap::mirrored_repeat: return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
  }
  static GLint gl_filter(TextureFilter f) {
    switch (f) {
      case TextureFilter::nearest: return GL_NEAREST;
      case TextureFilter::linear: return GL_LINEAR;
      case TextureFilter::nearest_mipmap_nearest: return GL_NEAREST_MIPMAP_NEAREST;
      case TextureFilter::linear_mipmap_nearest: return GL_LINEAR_MIPMAP_NEAREST;
      case TextureFilter::nearest_mipmap_linear: return GL_NEAREST_MIPMAP_LINEAR;
      case TextureFilter::linear_mipmap_linear: return GL_LINEAR_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
  }

  bool bind_texture(const TextureBinding& b, std::string& error) {
    if (!b.texture || b.texture->image.channels != 4 || b.texture->image.empty()) {
      error = "internal: a texture without RGBA pixels";
      return false;
    }
    const TextureImage& t = *b.texture;
    gl_.ActiveTexture(GL_TEXTURE0 + b.unit);
    const auto key = std::make_pair(t.key.a, t.key.b ^ (t.eight_bit ? 1u : 0u));
    auto it = textures_.find(key);
    if (it == textures_.end()) {
      // Bounded: a long run over many distinct textures starts the cache again.
      if (textures_.size() >= 256) {
        for (auto& [k, tex] : textures_) gl_.DeleteTextures(1, &tex.id);
        textures_.clear();
      }
      Texture tex;
      gl_.GenTextures(1, &tex.id);
      gl_.BindTexture(GL_TEXTURE_2D, tex.id);
      gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
      const Image& img = t.image;
      if (t.eight_bit) {
        // The chapters' upload: 8-bit codes as they are, no sRGB decoding (core/texture.h).
        std::vector<unsigned char> bytes(img.pixels.size());
        for (size_t i = 0; i < bytes.size(); ++i)
          bytes[i] = static_cast<unsigned char>(std::min(1.0f, std::max(0.0f, img.pixels[i])) * 255.0f + 0.5f);
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
      } else {
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, img.width, img.height, 0, GL_RGBA, GL_FLOAT, img.pixels.data());
      }
      it = textures_.emplace(key, tex).first;
    } else {
      gl_.BindTexture(GL_TEXTURE_2D, it->second.id);
    }
    if (b.sampler.mipmaps && !it->second.has_mipmaps) {
      gl_.GenerateMipmap(GL_TEXTURE_2D);
      it->second.has_mipmaps = true;
    }
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(b.sampler.wrap_s));
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(b.sampler.wrap_t));
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, gl_filter(b.sampler.min_filter));
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, gl_filter(b.sampler.mag_filter));
    // Without mipmaps the texture is complete at level 0 alone.
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, b.sampler.mipmaps ? 1000 : 0);
    return true;
  }

  std::unique_ptr<GlContext> ctx_;
  GlFunctions gl_;
  std::map<std::pair<uint64_t, uint64_t>, Texture> textures_;
  GLuint vao_ = 0, vbo_ = 0, fbo_ = 0, color_ = 0, depth_ = 0;
  int fbo_w_ = 0, fbo_h_ = 0;
  std::map<std::string, ProgramBuild> builds_;
  std::vector<Program> programs_;
  std::string description_;
  RendererFacts facts_;
};

}  // namespace

std::unique_ptr<Renderer> make_gl_renderer(std::unique_ptr<GlContext> context, std::string& error) {
  auto r = std::make_unique<GlRenderer>(std::move(context));
  if (!r->init(error)) return nullptr;
  return r;
}

}  // namespace sc
