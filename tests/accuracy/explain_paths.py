#!/usr/bin/env python3
"""The one explain path (harness/explain/explain.h) from every command that reaches it: run with both stages
given the way a student submits them (a folder of their own: explain said nothing there before), run with
one stage, run --watch --explain --fragment F (it explained F against F's own mutants before), and grade
(results.json's cause carries the student's line). Each names the mistake at the line of the student's file
where one edit fixes it, verified by rendering; an edit that passes in the case's view alone (a compensating
one) is passed over for the one that also passes seen from elsewhere. SHADERCHECK and SOURCE_DIR from ctest."""
import json, os, queue, re, shutil, subprocess, sys, tempfile, threading, time

SC, SRC = os.environ["SHADERCHECK"], os.environ["SOURCE_DIR"]
tmp = tempfile.mkdtemp(prefix="sc_explain_")
HANDOUT = os.path.join(SRC, "tests", "grade", "handout", "example22")
FRAG = open(os.path.join(HANDOUT, "specular.frag")).read()
VERT = open(os.path.join(HANDOUT, "specular.vert")).read()
WRONG_AMBIENT = FRAG.replace("ambientStrength = 0.1", "ambientStrength = 0.8")
WRONG_VIEW = FRAG.replace("normalize(viewPos - FragPos)", "normalize(FragPos - viewPos)")
AMBIENT_LINE = 1 + FRAG[:FRAG.index("ambientStrength = 0.1")].count("\n")
AMBIENT_COL = 1 + len(FRAG[:FRAG.index("0.1;")].rsplit("\n", 1)[1])
VIEW_LINE = 1 + FRAG[:FRAG.index("viewPos - FragPos")].count("\n")


def fail(msg):
    print("FAIL:", msg, file=sys.stderr)
    sys.exit(1)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


def causes(report):
    out = {}
    for c in json.load(open(report))["cases"]:
        if c["verdict"] != "fail":
            continue
        notes = [d for d in c["diagnostics"] if d["rule"].startswith("cause-")]
        if len(notes) != 1:
            fail(f"{c['name']}: {len(notes)} cause notes: {c['diagnostics']}")
        out[c["name"]] = notes[0]
    if not out:
        fail(f"no failing case in {report}")
    return out


def run(*args):
    report = os.path.join(tmp, f"r{len(os.listdir(tmp))}.json")
    p = subprocess.run([SC, "run", os.path.join(SRC, "cases", "specular"), "--explain", "--no-lint", "-j2", "-q",
                        "--json", report, *args], capture_output=True, text=True)
    if p.returncode != 1:
        fail(f"run {args}: exit {p.returncode}: {p.stderr[-2000:]}")
    return causes(report)


def verified_at(notes, file, line, term, column=None):
    for name, d in notes.items():
        if d["rule"] != "cause-" + term or d["file"] != file or d["line"] != line:
            fail(f"{name}: expected cause-{term} at {file}:{line}, got {d['rule']} at {d['file']}:{d['line']}: "
                 f"{d['message']}")
        if column is not None and d["column"] != column:
            fail(f"{name}: column {d['column']}, expected {column}")
        if "(verified by rendering)" not in d["message"]:
            fail(f"{name}: not verified: {d['message']}")


# 1. Both stages, in the student's own folder (the reference is read from the case's shaders/).
sub = os.path.join(tmp, "student")
frag = write(os.path.join(sub, "specular.frag"), WRONG_AMBIENT)
vert = write(os.path.join(sub, "specular.vert"), VERT)
notes = run("--vertex", vert, "--fragment", frag)
verified_at(notes, frag, AMBIENT_LINE, "ambient", AMBIENT_COL)
for d in notes.values():
    if "`0.8` here; with `0.1` your render matches the expected image (verified by rendering)" not in d["message"]:
        fail(d["message"])
print("ok: run --vertex V --fragment F names", frag + f":{AMBIENT_LINE}:{AMBIENT_COL}")

# 2. One stage; the case's own vertex shader copied to another path counts as the student's (it is correct).
verified_at(run("--fragment", frag), frag, AMBIENT_LINE, "ambient")
own_copy = shutil.copy(os.path.join(SRC, "shaders", "specular.vert"), os.path.join(tmp, "copied.vert"))
verified_at(run("--vertex", own_copy, "--fragment", frag), frag, AMBIENT_LINE, "ambient")
print("ok: run --fragment F, and with the case's own vertex shader copied")

# 3. run --watch --explain --fragment F: explained against the case's own shaders, again after each save.
wfrag = write(os.path.join(tmp, "watched", "specular.frag"), WRONG_AMBIENT)
proc = subprocess.Popen([SC, "run", "--watch", "--explain", "--no-lint", "--jobs", "1",
                         os.path.join(SRC, "cases", "specular", "specular-highlight.yaml"), "--fragment", wfrag],
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1,
                        env=dict(os.environ, SHADERCHECK_CACHE_DIR=os.path.join(tmp, "cache")))
lines, log = queue.Queue(), []
threading.Thread(target=lambda: [lines.put(l.rstrip("\n")) for l in proc.stdout] + [lines.put(None)],
                 daemon=True).start()


def expect(pattern, timeout=120):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        try:
            line = lines.get(timeout=0.2)
        except queue.Empty:
            continue
        if line is None:
            break
        log.append(line)
        if re.search(pattern, line):
            return line
    proc.kill()
    fail(f"watch: no line /{pattern}/; output:\n" + "\n".join(log))


try:
    expect(re.escape(f"{wfrag}:{AMBIENT_LINE}:{AMBIENT_COL}: note: likely cause (ambient): `0.8` here; with `0.1`"))
    time.sleep(1.5)
    new = wfrag + ".new"
    write(new, WRONG_VIEW)
    os.rename(new, wfrag)
    expect(re.escape(f"{wfrag}:{VIEW_LINE}:") + r".*likely cause \(view-direction\).*verified by rendering")
finally:
    proc.terminate()
    proc.wait(timeout=30)
print("ok: run --watch --explain --fragment F, before and after a save")

# 4. grade: the cause in results.json is on the student's line.
subs = os.path.join(tmp, "submissions")
write(os.path.join(subs, "alice", "specular.frag"), WRONG_AMBIENT)
write(os.path.join(subs, "alice", "specular.vert"), VERT)
out = os.path.join(tmp, "grades")
p = subprocess.run([SC, "grade", os.path.join(SRC, "assignments", "lab09.yaml"), "--submissions", subs, "--out", out,
                    "--no-lint", "-q", "-j2"], capture_output=True, text=True)
if p.returncode != 0:
    fail(f"grade: exit {p.returncode}: {p.stderr[-2000:]}")
student = json.load(open(os.path.join(out, "results.json")))["students"][0]
seen = 0
for e in student["exercises"]:
    for c in e["cases"]:
        if e["name"] != "specular" or c["verdict"] != "fail" or c["visibility"] == "hidden":
            continue
        cause = c.get("cause") or fail(f"{c['name']}: no cause")
        if (cause["term"], cause["file"], cause["line"], cause["column"]) != ("ambient", "specular.frag", AMBIENT_LINE,
                                                                              AMBIENT_COL):
            fail(f"grade {c['name']}: {cause}")
        seen += 1
if not seen:
    fail("grade: no failing visible specular case")
print(f"ok: grade names specular.frag:{AMBIENT_LINE}:{AMBIENT_COL} in results.json")
# 5. Seen from elsewhere (explain/other_views.h): in materials-emerald-away the view vector made the light's
#    takes away the highlight that an unnormalised light vector in reflect() (`reflect(-L, N)`, L = lightPos -
#    FragPos) puts on the face in view; other views show it still there, so the light vector is named.
UNNORM = os.path.join(SRC, "tests", "accuracy", "corpus", "materials", "fail", "batch2_reflect_unnormalised_lightvec.frag")
report = os.path.join(tmp, "elsewhere.json")
p = subprocess.run([SC, "run", os.path.join(SRC, "cases", "materials", "materials-emerald-away.yaml"), "--fragment",
                    UNNORM, "--explain", "--no-lint", "-q", "--json", report], capture_output=True, text=True)
if p.returncode != 1:
    fail(f"run emerald-away: exit {p.returncode}: {p.stderr[-2000:]}")
REFLECT_LINE = 1 + open(UNNORM).read().split("reflect(-L, N)")[0].count("\n")
verified_at(causes(report), UNNORM, REFLECT_LINE, "light-direction")
for d in causes(report).values():
    if "`L` here; with `normalize(L)` your render matches" not in d["message"]:
        fail(d["message"])
print(f"ok: the compensating edit that suits one view is passed over; named at {REFLECT_LINE}")
shutil.rmtree(tmp, ignore_errors=True)
