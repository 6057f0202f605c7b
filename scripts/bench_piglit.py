#!/usr/bin/env python3
"""shadercheck against piglit's shader_runner on the same work, side by side in one run
(/work/shared/design/peers.md says how to make that fair).

Each of our single-object case files becomes an equivalent .shader_test: the same shaders,
uniforms, matrices (model, lookAt view, perspective projection, as render/scene.cpp builds
them, in double precision), clear colour, size and cube, and six `probe rgb` lines taken from
our golden at interior pixels (piglit has no whole-image comparison). Every generated file is
run once first and must pass, so both sides check renders that agree.

Three measurements, each the median of --repeats runs, configurations interleaved:
  one case, warm:  `shadercheck run CASE.yaml` vs `shader_runner FILE -auto -fbo` (one process);
  shipped suite, cold:  every single-object shipped case; shadercheck in one run (default
                   --jobs, one worker per core) vs one shader_runner process per file, as `piglit
                   run` does (sequential and, to be fair on a multi-core machine, two at a time);
  100 cases, cold: 100 generated cases over the three shipped single-object shader pairs
                   (uniforms, camera and model vary), blessed first.
Cold: MESA_SHADER_CACHE_DISABLE=true for both (and a fresh shadercheck digest cache; the
goldens' .shadercheck-digests sidecar, which bless writes and the checkout holds, is present).
Warm: a Mesa shader cache (MESA_SHADER_CACHE_DIR) and digest cache filled by an untimed run.

Our side does strictly more per case: a whole-image comparison (65536 pixels, digest first),
lint of each shader pair, per-case JSON-able results; piglit checks six pixels.

usage: scripts/bench_piglit.py [--repeats 11] [--shadercheck BIN] [--markdown]
needs: piglit (Debian package), python3-yaml
"""
import argparse, math, os, platform, shutil, statistics, struct, subprocess, sys, tempfile, time, zlib

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SC = os.path.join(ROOT, "build", "shadercheck")


def find_shader_runner():
    try:
        out = subprocess.run(["dpkg", "-L", "piglit"], capture_output=True, text=True).stdout
    except FileNotFoundError:
        out = ""
    for line in out.splitlines():
        if line.endswith("/bin/shader_runner"):
            return line
    sys.exit("piglit's shader_runner not found: apt-get install --no-install-recommends piglit")


# ---- matrices, as render/scene.cpp computes them with GLM (column-major) ----
def normalize(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def matmul(a, b):  # 4x4, m[col][row]
    return [[sum(a[k][r] * b[c][k] for k in range(4)) for r in range(4)] for c in range(4)]


def identity():
    return [[1.0 if r == c else 0.0 for r in range(4)] for c in range(4)]


def look_at(eye, center, up):
    f = normalize([center[i] - eye[i] for i in range(3)])
    s = normalize(cross(f, up))
    u = cross(s, f)
    m = identity()
    for i in range(3):
        m[i][0], m[i][1], m[i][2] = s[i], u[i], -f[i]
    m[3][0], m[3][1], m[3][2] = -dot(s, eye), -dot(u, eye), dot(f, eye)
    return m


def perspective(fovy_deg, aspect, near, far):
    t = math.tan(math.radians(fovy_deg) / 2)
    m = [[0.0] * 4 for _ in range(4)]
    m[0][0] = 1 / (aspect * t)
    m[1][1] = 1 / t
    m[2][2] = -(far + near) / (far - near)
    m[2][3] = -1
    m[3][2] = -(2 * far * near) / (far - near)
    return m


def translate(m, v):
    t = identity()
    t[3][0], t[3][1], t[3][2] = v
    return matmul(m, t)


def rotate(m, deg, axis):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    x, y, z = normalize(axis)
    tmp = [(1 - c) * x, (1 - c) * y, (1 - c) * z]
    r = identity()
    r[0][0], r[0][1], r[0][2] = c + tmp[0] * x, tmp[0] * y + s * z, tmp[0] * z - s * y
    r[1][0], r[1][1], r[1][2] = tmp[1] * x - s * z, c + tmp[1] * y, tmp[1] * z + s * x
    r[2][0], r[2][1], r[2][2] = tmp[2] * x + s * y, tmp[2] * y - s * x, c + tmp[2] * z
    return matmul(m, r)


def scale(m, v):
    t = identity()
    t[0][0], t[1][1], t[2][2] = v
    return matmul(m, t)


def mat_text(m):
    return " ".join(repr(float(m[c][r])) for c in range(4) for r in range(4))


# ---- the lab's cube (render/cube_mesh.cpp) ----
FACES = [((0, 0, -1), [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, -1)]),
         ((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1)]),
         ((-1, 0, 0), [(-1, 1, 1), (-1, 1, -1), (-1, -1, -1), (-1, -1, -1), (-1, -1, 1), (-1, 1, 1)]),
         ((1, 0, 0), [(1, 1, 1), (1, 1, -1), (1, -1, -1), (1, -1, -1), (1, -1, 1), (1, 1, 1)]),
         ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (1, -1, 1), (-1, -1, 1), (-1, -1, -1)]),
         ((0, 1, 0), [(-1, 1, -1), (1, 1, -1), (1, 1, 1), (1, 1, 1), (-1, 1, 1), (-1, 1, -1)])]


def vertex_data():
    rows = ["aPos/float/vec3 aNormal/float/vec3"]
    for n, verts in FACES:
        for v in verts:
            rows.append(" ".join(f"{0.5 * c:g}" for c in v) + "  " + " ".join(f"{c:g}" for c in n))
    return "\n".join(rows)


# ---- PNG (8-bit RGB/RGBA, not interlaced), for the probes ----
def read_png(path):
    data = open(path, "rb").read()
    pos, idat, w, h, ctype = 8, b"", 0, 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), path
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    bpp = 4 if ctype == 6 else 3
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, bpp, rows


def probes(golden, clear, count=6):
    w, h, bpp, rows = read_png(golden)
    px = lambda x, y: tuple(rows[y][x * bpp:x * bpp + 3])
    bg = tuple(round(c * 255) for c in clear[:3])
    out = []
    for y in range(8, h - 8, 17):
        for x in range(8, w - 8, 13):
            p = px(x, y)
            if p == bg:
                continue
            # interior pixels only: every neighbour within one code of it
            if all(max(abs(a - b) for a, b in zip(p, px(x + dx, y + dy))) <= 1 for dx in (-2, 0, 2) for dy in (-2, 0, 2)):
                out.append((x, h - 1 - y, p))  # piglit's y counts from the bottom
    step = max(1, len(out) // count)
    return out[::step][:count]


# ---- .shader_test from a case file ----
def glsl_types(*texts):
    import re
    structs, uniforms = {}, {}
    for t in texts:
        t = re.sub(r"//.*", "", t)
        for name, body in re.findall(r"struct\s+(\w+)\s*\{([^}]*)\}", t):
            structs[name] = re.findall(r"(\w+)\s+(\w+)\s*;", body)
        for ty, name in re.findall(r"uniform\s+(\w+)\s+(\w+)\s*;", t):
            uniforms[name] = ty
    flat = {}
    for name, ty in uniforms.items():
        if ty in structs:
            for mty, mname in structs[ty]:
                flat[f"{name}.{mname}"] = mty
        else:
            flat[name] = ty
    return flat


def shader_test(case_path, size):
    case = yaml.safe_load(open(case_path))
    here = os.path.dirname(case_path)
    vs = open(os.path.join(here, case["shaders"]["vertex"])).read()
    fs = open(os.path.join(here, case["shaders"]["fragment"])).read()
    cam = dict(position=[0, 0, 3], target=[0, 0, 0], up=[0, 1, 0], fov=45, near=0.1, far=100)
    cam.update(case.get("camera", {}))
    m = identity()
    model = case.get("model", {})
    if "translate" in model: m = translate(m, model["translate"])
    if "rotate" in model and model["rotate"].get("degrees", 0):
        m = rotate(m, model["rotate"]["degrees"], model["rotate"].get("axis", [0, 1, 0]))
    if "scale" in model:
        s = model["scale"]
        m = scale(m, [s, s, s] if isinstance(s, (int, float)) else s)
    w, h = case.get("size", [size, size])
    clear = case.get("clear", [0, 0, 0, 1])
    if len(clear) == 3: clear = clear + [1]
    types = glsl_types(vs, fs)
    uniforms = {}
    def flatten(prefix, v):  # `material: {ambient: ...}` is `material.ambient`
        if isinstance(v, dict):
            for k, x in v.items():
                flatten(f"{prefix}.{k}" if prefix else k, x)
        else:
            uniforms[prefix] = v
    flatten("", case.get("uniforms", {}))
    if "viewPos" in types and "viewPos" not in uniforms:
        uniforms["viewPos"] = cam["position"]
    lines = [f"uniform mat4 model {mat_text(m)}",
             f"uniform mat4 view {mat_text(look_at(cam['position'], cam['target'], cam['up']))}",
             f"uniform mat4 projection {mat_text(perspective(cam['fov'], w / h, cam['near'], cam['far']))}"]
    for name, value in uniforms.items():
        ty = types.get(name)
        if ty is None:
            continue
        vals = value if isinstance(value, list) else [value]
        lines.append(f"uniform {ty} {name} " + " ".join(repr(float(v)) if ty.startswith(("vec", "float", "mat"))
                                                        else str(int(v)) for v in vals))
    golden = os.path.join(here, case["golden"])
    probe_lines = [f"probe rgb {x} {y} " + " ".join(f"{c / 255:.6f}" for c in p) for x, y, p in probes(golden, clear)]
    return f"""[require]
GL CORE >= 3.3
GLSL >= 3.30
SIZE {w} {h}
depthbuffer

[vertex shader]
{vs}
[fragment shader]
{fs}
[vertex data]
{vertex_data()}

[test]
clear color {' '.join(str(float(c)) for c in clear)}
clear depth 1.0
clear
enable GL_DEPTH_TEST
{chr(10).join(lines)}
draw arrays GL_TRIANGLES 0 36
{chr(10).join(probe_lines)}
"""


SHIPPED_PAIRS = [("specular", {"objectColor": [1.0, 0.5, 0.31], "lightColor": [1.0, 1.0, 1.0], "lightPos": [0.6, 0.6, 2.0]}),
                 ("basic_lighting", {"objectColor": [1.0, 0.5, 0.31], "lightColor": [1.0, 1.0, 1.0], "lightPos": [1.2, 1.0, 2.0]}),
                 ("materials", {"material.ambient": [1.0, 0.5, 0.31], "material.diffuse": [1.0, 0.5, 0.31],
                                "material.specular": [0.5, 0.5, 0.5], "material.shininess": 32.0,
                                "light.position": [0.7, 0.5, 2.0], "light.ambient": [0.2, 0.2, 0.2],
                                "light.diffuse": [0.5, 0.5, 0.5], "light.specular": [1.0, 1.0, 1.0]})]


def make_generated(folder, n):
    os.makedirs(os.path.join(folder, "g"), exist_ok=True)
    for i in range(n):
        pair, base = SHIPPED_PAIRS[i % 3]
        t = i / max(1, n - 1)
        u = {}
        for k, v in base.items():
            u[k] = [round(c * (0.6 + 0.4 * ((t + j * 0.3) % 1)), 4) for j, c in enumerate(v)] if isinstance(v, list) else v
        yaml_text = yaml.safe_dump({
            "shaders": {"vertex": f"{ROOT}/shaders/{pair}.vert", "fragment": f"{ROOT}/shaders/{pair}.frag"},
            "camera": {"position": [round(0.8 * math.sin(6.28 * t), 4), 0.4, 3]},
            "model": {"rotate": {"axis": [0, 1, 0], "degrees": round(-30 + 60 * t, 3)}},
            "uniforms": u, "golden": f"g/c{i:03d}.png"}, default_flow_style=True, sort_keys=False)
        open(os.path.join(folder, f"c{i:03d}.yaml"), "w").write(yaml_text)
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".yaml"))


def timed(cmd, env):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return (time.perf_counter() - t0) * 1000, p


def main():
    global SC
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=11)
    ap.add_argument("--shadercheck", default=SC)
    ap.add_argument("--generated", type=int, default=100)
    a = ap.parse_args()
    SC = a.shadercheck
    runner = find_shader_runner()
    load_before = os.getloadavg()
    tmp = tempfile.mkdtemp(prefix="sc_piglit_")
    base_env = dict(os.environ, PIGLIT_PLATFORM="surfaceless_egl")
    base_env.pop("MESA_SHADER_CACHE_DISABLE", None)
    try:
        shipped = []
        for root, _, names in os.walk(os.path.join(ROOT, "cases")):
            for n in sorted(names):
                p = os.path.join(root, n)
                if n.endswith(".yaml") and "objects" not in yaml.safe_load(open(p)):
                    shipped.append(p)
        shipped.sort()
        gen_dir = os.path.join(tmp, "gen")
        generated = make_generated(gen_dir, a.generated)
        cold_cache = lambda tag: dict(base_env, MESA_SHADER_CACHE_DISABLE="true",
                                      SHADERCHECK_CACHE_DIR=os.path.join(tmp, "digests-" + tag + str(time.monotonic_ns())))
        warm_env = dict(base_env, MESA_SHADER_CACHE_DIR=os.path.join(tmp, "mesa-warm"),
                        SHADERCHECK_CACHE_DIR=os.path.join(tmp, "digests-warm"))
        p = subprocess.run([SC, "bless", "-q", gen_dir], env=warm_env, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit("bless of the generated cases failed:\n" + p.stdout + p.stderr)

        tests = {}
        for c in shipped + generated:
            t = os.path.join(tmp, "piglit", os.path.relpath(c, "/").replace("/", "_")[:-5] + ".shader_test")
            os.makedirs(os.path.dirname(t), exist_ok=True)
            open(t, "w").write(shader_test(c, 256))
            tests[c] = t
        # Both sides must agree before either is timed.
        bad = []
        for c, t in tests.items():
            p = subprocess.run([runner, t, "-auto", "-fbo", "-ignore-missing-uniforms"], env=warm_env,
                               capture_output=True, text=True)
            if p.returncode != 0 or '"result": "pass"' not in p.stdout:
                bad.append((c, p.returncode, (p.stdout + p.stderr)[-400:]))
        for c, rc, out in bad:
            print(f"piglit does not pass {c} (rc {rc}):\n{out}", file=sys.stderr)
        if bad:
            sys.exit(1)
        for paths in (shipped, generated):
            p = subprocess.run([SC, "run", "-q"] + paths, env=warm_env, capture_output=True, text=True)
            if p.returncode != 0:
                sys.exit("shadercheck does not pass:\n" + p.stdout + p.stderr)

        one_case, one_test = shipped[0], tests[shipped[0]]
        piglit = lambda t: [runner, t, "-auto", "-fbo", "-ignore-missing-uniforms"]
        def piglit_each(files, env, parallel):
            # one process per file, like `piglit run`; `parallel` at a time
            t0 = time.perf_counter()
            procs, it = [], iter(files)
            running = []
            for f in it:
                running.append(subprocess.Popen(piglit(tests[f]), env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
                if len(running) >= parallel:
                    running.pop(0).wait()
            for r in running: r.wait()
            return (time.perf_counter() - t0) * 1000

        times = {k: [] for k in ("one_piglit", "one_sc", "suite_piglit", "suite_piglit_p2", "suite_sc",
                                 "suite_piglit_warm", "suite_sc_warm", "gen_piglit", "gen_piglit_p2", "gen_sc")}
        for r in range(a.repeats):
            times["one_piglit"].append(timed(piglit(one_test), warm_env)[0])
            times["one_sc"].append(timed([SC, "run", "-q", one_case], warm_env)[0])
            times["suite_piglit"].append(piglit_each(shipped, cold_cache("p"), 1))
            times["suite_piglit_p2"].append(piglit_each(shipped, cold_cache("p"), 2))
            times["suite_sc"].append(timed([SC, "run", "-q"] + shipped, cold_cache("s"))[0])
            times["suite_piglit_warm"].append(piglit_each(shipped, warm_env, 1))
            times["suite_sc_warm"].append(timed([SC, "run", "-q"] + shipped, warm_env)[0])
            if r < max(3, a.repeats // 3):  # 100 cold piglit processes take ~10 s a run
                times["gen_piglit"].append(piglit_each(generated, cold_cache("p"), 1))
                times["gen_piglit_p2"].append(piglit_each(generated, cold_cache("p"), 2))
                times["gen_sc"].append(timed([SC, "run", "-q", gen_dir], cold_cache("s"))[0])
        med = {k: statistics.median(v) for k, v in times.items()}
        rng = {k: (min(v), max(v)) for k, v in times.items()}
        mesa = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "libosmesa6"], capture_output=True, text=True).stdout
        pig = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "piglit"], capture_output=True, text=True).stdout
        cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
        print(f"machine: {cpu}, {os.cpu_count()} cores, {platform.platform()}; Mesa {mesa}; piglit {pig}; "
              f"load average before: {load_before[0]:.2f}, after: {os.getloadavg()[0]:.2f}")
        print(f"medians of {a.repeats} runs ({len(times['gen_sc'])} for the 100 cases), ms [min-max]\n")
        print("| measurement | piglit shader_runner | shadercheck | ratio (piglit / shadercheck) |")
        print("|---|---|---|---|")
        def row(label, pk, sk, note=""):
            print(f"| {label} | {med[pk]:.1f} [{rng[pk][0]:.0f}-{rng[pk][1]:.0f}] | {med[sk]:.1f} "
                  f"[{rng[sk][0]:.0f}-{rng[sk][1]:.0f}] | **{med[pk] / med[sk]:.2f}x**{note} |")
        row("one case, warm, one process", "one_piglit", "one_sc")
        row(f"{len(shipped)} shipped cases, cold, piglit one process per file", "suite_piglit", "suite_sc")
        row(f"{len(shipped)} shipped cases, cold, piglit 2 processes at a time", "suite_piglit_p2", "suite_sc")
        row(f"{len(shipped)} shipped cases, warm, piglit one process per file", "suite_piglit_warm", "suite_sc_warm")
        row(f"{len(generated)} cases, cold, piglit one process per file", "gen_piglit", "gen_sc")
        row(f"{len(generated)} cases, cold, piglit 2 processes at a time", "gen_piglit_p2", "gen_sc")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
