// The OSMesa implementation of Renderer: a GL 3.3 core context drawing into an
// RGBA32F + DEPTH24 framebuffer object. The only file that includes GL.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <vector>

#include "core/mesa_log.h"
#include "render/cube_mesh.h"
#include "render/renderer.h"

namespace sc {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

const char* gl_type_name(GLenum t) {
  switch (t) {
    case GL_FLOAT: return "float";
    case GL_FLOAT_VEC2: return "vec2";
    case GL_FLOAT_VEC3: return "vec3";
    case GL_FLOAT_VEC4: return "vec4";
    case GL_INT: return "int";
    case GL_INT_VEC2: return "ivec2";
    case GL_INT_VEC3: return "ivec3";
    case GL_INT_VEC4: return "ivec4";
    case GL_UNSIGNED_INT: return "uint";
    case GL_UNSIGNED_INT_VEC2: return "uvec2";
    case GL_UNSIGNED_INT_VEC3: return "uvec3";
    case GL_UNSIGNED_INT_VEC4: return "uvec4";
    case GL_BOOL: return "bool";
    case GL_BOOL_VEC2: return "bvec2";
    case GL_BOOL_VEC3: return "bvec3";
    case GL_BOOL_VEC4: return "bvec4";
    case GL_FLOAT_MAT2: return "mat2";
    case GL_FLOAT_MAT3: return "mat3";
    case GL_FLOAT_MAT4: return "mat4";
    case GL_FLOAT_MAT2x3: return "mat2x3";
    case GL_FLOAT_MAT2x4: return "mat2x4";
    case GL_FLOAT_MAT3x2: return "mat3x2";
    case GL_FLOAT_MAT3x4: return "mat3x4";
    case GL_FLOAT_MAT4x2: return "mat4x2";
    case GL_FLOAT_MAT4x3: return "mat4x3";
    case GL_SAMPLER_2D: return "sampler2D";
    case GL_SAMPLER_CUBE: return "samplerCube";
    case GL_SAMPLER_3D: return "sampler3D";
    default: return "an unsupported type";
  }
}

std::string shader_log(GLuint shader) {
  GLint len = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::string log(len > 0 ? len : 0, '\0');
  if (len > 0) glGetShaderInfoLog(shader, len, nullptr, log.data());
  while (!log.empty() && log.back() == '\0') log.pop_back();
  return log;
}

std::string program_log(GLuint program) {
  GLint len = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
  std::string log(len > 0 ? len : 0, '\0');
  if (len > 0) glGetProgramInfoLog(program, len, nullptr, log.data());
  while (!log.empty() && log.back() == '\0') log.pop_back();
  return log;
}

struct Program {
  GLuint id = 0;
  std::map<std::string, GLint> locations;
};

class OsmesaRenderer final : public Renderer {
 public:
  bool init(std::string& error) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) {
      error = "OSMesa could not create a GL 3.3 core context";
      return false;
    }
    // OSMesa needs a buffer to make the context current; all drawing goes to an FBO.
    dummy_.assign(16 * 16 * 4, 0);
    if (!OSMesaMakeCurrent(ctx_, dummy_.data(), GL_UNSIGNED_BYTE, 16, 16)) {
      error = "OSMesaMakeCurrent failed";
      return false;
    }
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const auto& v = cube_vertices();
    glBufferData(GL_ARRAY_BUFFER, sizeof(float) * v.size(), v.data(), GL_STATIC_DRAW);
    const GLsizei stride = kCubeFloatsPerVertex * sizeof(float);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(1);
    // Read back what the shader wrote, NaN and values outside [0,1] included.
    glClampColor(GL_CLAMP_READ_COLOR, GL_FALSE);
    description_ = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + "; " +
                   reinterpret_cast<const char*>(glGetString(GL_VERSION));
    facts_.backend = "osmesa";
    facts_.fingerprint = description_;
    glGetIntegerv(GL_MAJOR_VERSION, &facts_.gl_major);
    glGetIntegerv(GL_MINOR_VERSION, &facts_.gl_minor);
    GLint n = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i)
      facts_.extensions.emplace_back(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i)));
    return glGetError() == GL_NO_ERROR || (error = "GL error during set-up", false);
  }

  ~OsmesaRenderer() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }

  ProgramBuild build(const ShaderSource& vs, const ShaderSource& fs) override {
    std::string key = vs.text + '\0' + fs.text;
    auto hit = builds_.find(key);
    if (hit != builds_.end()) return hit->second;
    ProgramBuild out = compile_and_link(vs, fs);
    builds_.emplace(std::move(key), out);
    return out;
  }

  RenderOutput render(const FrameSpec& frame) override {
    RenderOutput out;
    auto t0 = std::chrono::steady_clock::now();
    if (!bind_target(frame.width, frame.height, out.error)) return out;
    glViewport(0, 0, frame.width, frame.height);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearColor(frame.clear[0], frame.clear[1], frame.clear[2], frame.clear[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBindVertexArray(vao_);
    for (const Draw& d : frame.draws) {
      if (d.program < 0 || d.program >= static_cast<int>(programs_.size())) {
        out.error = "internal: draw names an unknown program";
        return out;
      }
      const Program& p = programs_[d.program];
      glUseProgram(p.id);
      for (const UniformSetting& s : d.uniforms) apply(p, s);
      glDrawArrays(GL_TRIANGLES, 0, kCubeVertexCount);
    }
    glFinish();
    out.draw_ms = ms_since(t0);
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
      out.error = "GL error 0x" + hex(err) + " while drawing";
      return out;
    }
    auto t1 = std::chrono::steady_clock::now();
    out.image.width = frame.width;
    out.image.height = frame.height;
    out.image.channels = 4;
    out.image.pixels.resize(static_cast<size_t>(frame.width) * frame.height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, frame.width, frame.height, GL_RGBA, GL_FLOAT, out.image.pixels.data());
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
      glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
      return true;
    }
    if (fbo_) {
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(1, &color_);
      glDeleteRenderbuffers(1, &depth_);
    }
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      error = "framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " is incomplete (0x" + hex(status) + ")";
      glDeleteFramebuffers(1, &fbo_);
      fbo_ = 0;
      return false;
    }
    fbo_w_ = w;
    fbo_h_ = h;
    return true;
  }

  GLuint compile(GLenum stage, const ShaderSource& src, ProgramBuild& out) {
    GLuint sh = glCreateShader(stage);
    const char* text = src.text.c_str();
    GLint len = static_cast<GLint>(src.text.size());
    glShaderSource(sh, 1, &text, &len);
    glCompileShader(sh);
    GLint ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    Diagnostics ds = parse_mesa_compile_log(shader_log(sh), src.path, src.text);
    out.diagnostics.insert(out.diagnostics.end(), ds.begin(), ds.end());
    if (!ok) {
      if (!has_errors(ds))
        out.diagnostics.push_back(make_error(src.path, 0, 0, "compile", "the shader does not compile"));
      glDeleteShader(sh);
      return 0;
    }
    return sh;
  }

  ProgramBuild compile_and_link(const ShaderSource& vs, const ShaderSource& fs) {
    ProgramBuild out;
    GLuint v = compile(GL_VERTEX_SHADER, vs, out);
    GLuint f = compile(GL_FRAGMENT_SHADER, fs, out);
    if (!v || !f) {
      if (v) glDeleteShader(v);
      if (f) glDeleteShader(f);
      out.status = ProgramBuild::Status::compile_error;
      return out;
    }
    GLuint prog = glCreateProgram();
    glAttachShader(prog, v);
    glAttachShader(prog, f);
    // The lab's layout; layout(location = N) in the shader takes precedence.
    glBindAttribLocation(prog, 0, "aPos");
    glBindAttribLocation(prog, 1, "aNormal");
    glLinkProgram(prog);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    Diagnostics ds = parse_mesa_link_log(program_log(prog), vs.path, vs.text, fs.path, fs.text);
    out.diagnostics.insert(out.diagnostics.end(), ds.begin(), ds.end());
    if (!ok) {
      if (!has_errors(ds))
        out.diagnostics.push_back(make_error(fs.path, 0, 0, "link", "the shaders do not link"));
      glDeleteProgram(prog);
      out.status = ProgramBuild::Status::link_error;
      return out;
    }
    // Mesa's disk cache skips compiling a program it has seen, and with it the
    // warnings: keep them only for failed builds (never cached), so a case's output
    // is the same on every run. The linter reports such findings deterministically.
    out.diagnostics.erase(std::remove_if(out.diagnostics.begin(), out.diagnostics.end(),
                                         [](const Diagnostic& d) { return d.severity != Severity::error; }),
                          out.diagnostics.end());
    Program p;
    p.id = prog;
    GLint count = 0;
    glGetProgramiv(prog, GL_ACTIVE_UNIFORMS, &count);
    for (GLint i = 0; i < count; ++i) {
      char name[512];
      GLsizei len = 0;
      GLint size = 0;
      GLenum type = 0;
      glGetActiveUniform(prog, i, sizeof(name), &len, &size, &type, name);
      std::string n(name, len);
      GLint loc = glGetUniformLocation(prog, n.c_str());
      if (loc < 0 || n.compare(0, 3, "gl_") == 0) continue;  // block members, built-ins
      p.locations[n] = loc;
      out.uniforms.push_back(ActiveUniform{n, glsl_type_from_name(gl_type_name(type)), size});
    }
    GLint inputs = 0;
    glGetProgramiv(prog, GL_ACTIVE_ATTRIBUTES, &inputs);
    for (GLint i = 0; i < inputs; ++i) {
      char name[512];
      GLsizei len = 0;
      GLint size = 0;
      GLenum type = 0;
      glGetActiveAttrib(prog, static_cast<GLuint>(i), sizeof(name), &len, &size, &type, name);
      std::string n(name, static_cast<size_t>(len));
      if (n.compare(0, 3, "gl_") == 0) continue;
      out.attributes.push_back(ActiveAttribute{n, glGetAttribLocation(prog, n.c_str())});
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
      case GlslBase::float_: {
        std::vector<float> f(s.values.begin(), s.values.end());
        if (s.type.is_matrix()) {
          if (s.type.columns == 2) glUniformMatrix2fv(loc, n, GL_FALSE, f.data());
          if (s.type.columns == 3) glUniformMatrix3fv(loc, n, GL_FALSE, f.data());
          if (s.type.columns == 4) glUniformMatrix4fv(loc, n, GL_FALSE, f.data());
        } else {
          if (s.type.components == 1) glUniform1fv(loc, n, f.data());
          if (s.type.components == 2) glUniform2fv(loc, n, f.data());
          if (s.type.components == 3) glUniform3fv(loc, n, f.data());
          if (s.type.components == 4) glUniform4fv(loc, n, f.data());
        }
        break;
      }
      case GlslBase::int_:
      case GlslBase::bool_: {
        std::vector<GLint> iv(s.values.begin(), s.values.end());
        if (s.type.components == 1) glUniform1iv(loc, n, iv.data());
        if (s.type.components == 2) glUniform2iv(loc, n, iv.data());
        if (s.type.components == 3) glUniform3iv(loc, n, iv.data());
        if (s.type.components == 4) glUniform4iv(loc, n, iv.data());
        break;
      }
      case GlslBase::uint_: {
        std::vector<GLuint> uv(s.values.begin(), s.values.end());
        if (s.type.components == 1) glUniform1uiv(loc, n, uv.data());
        if (s.type.components == 2) glUniform2uiv(loc, n, uv.data());
        if (s.type.components == 3) glUniform3uiv(loc, n, uv.data());
        if (s.type.components == 4) glUniform4uiv(loc, n, uv.data());
        break;
      }
      case GlslBase::other:
        break;
    }
  }

  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> dummy_;
  GLuint vao_ = 0, vbo_ = 0, fbo_ = 0, color_ = 0, depth_ = 0;
  int fbo_w_ = 0, fbo_h_ = 0;
  std::map<std::string, ProgramBuild> builds_;
  std::vector<Program> programs_;
  std::string description_;
  RendererFacts facts_;
};

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer(std::string& error) {
  auto r = std::make_unique<OsmesaRenderer>();
  if (!r->init(error)) return nullptr;
  return r;
}

}  // namespace sc
