#!/usr/bin/env python3
"""`shadercheck lsp` at the JSON-RPC level: the life cycle, malformed frames, unknown
methods, out-of-order and cancelled requests, lint diagnostics on unsaved text with the
same messages and rule ids as `shadercheck lint`, incremental edits in UTF-16, no stale
diagnostics after a burst of edits, a 10 MB file and the hostile shaders of tests/e2e.
Lint only here (--no-verdicts); verdicts_test.py renders.
Environment: SHADERCHECK (the front end), SOURCE_DIR."""
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lsp_client import LspClient, Tests, rng, uri  # noqa: E402

SC = os.path.abspath(os.environ["SHADERCHECK"])
SRC = os.path.abspath(os.environ["SOURCE_DIR"])
TMP = tempfile.mkdtemp(prefix="sc-lsp-protocol-")
T = Tests()
check, test = T.check, T.test


def server(*args, init=True, **kw):
    c = LspClient([SC, "lsp", "--no-verdicts", *args], cwd=TMP)
    if init:
        c.initialize(TMP, **kw)
    return c


def write(name, text):
    p = os.path.join(TMP, name)
    os.makedirs(os.path.dirname(p), exist_ok=True)
    with open(p, "w") as f:
        f.write(text)
    return p


def lint_json(path):
    out = subprocess.run([SC, "lint", "--no-config", "--format", "json", path], capture_output=True, text=True)
    return json.loads(out.stdout)["diagnostics"]


BROKEN = """#version 330 core
out vec4 FragColor;
uniform vec3 viewPos;
in vec3 Normal;
void main()
{
    float s = pow(dot(Normal, viewPos), 32.0);
    if (s == 1.0) s = 0.5;
    FragColor = vec4(s) + undefinedThing;
}
"""


@test
def life_cycle():
    c = server(init=False)
    r = c.request("textDocument/hover", {"textDocument": {"uri": "file:///x.frag"}, "position": {"line": 0, "character": 0}})
    check(r.get("error", {}).get("code") == -32002, "a request before initialize is ServerNotInitialized: %r" % r)
    r = c.initialize(TMP)
    caps = r["result"]["capabilities"]
    check(caps["textDocumentSync"]["change"] == 2, "incremental sync offered")
    check(caps["positionEncoding"] == "utf-16", "utf-16 without an offer: %r" % caps["positionEncoding"])
    check(r["result"]["serverInfo"]["name"] == "shadercheck", "serverInfo")
    r = c.request("initialize", {"capabilities": {}})
    check(r.get("error", {}).get("code") == -32600, "a second initialize is refused: %r" % r)
    r, rc = c.shutdown()
    check(r.get("result", 1) is None and rc == 0, "shutdown then exit: exit status 0, got %r" % rc)
    c = server()
    c.notify("exit")
    check(c.proc.wait(30) == 1, "exit without shutdown: exit status 1")
    c = server(init=False)
    c.proc.stdin.close()
    check(c.proc.wait(30) == 1, "input that ends: exit status 1, no hang")


@test
def utf8_offered():
    c = server(init=False)
    r = c.initialize(TMP, capabilities={"general": {"positionEncodings": ["utf-8", "utf-16"]}})
    check(r["result"]["capabilities"]["positionEncoding"] == "utf-8", "utf-8 chosen when offered")
    p = write("enc/u8.frag", "#version 330 core\nout vec4 F;\n/* \u00e9\u00e9 */ void main() { F = vec4(1.0) + q; }\n")
    u = c.open(p)
    t, d = c.wait_diagnostics(u)
    q = [x for x in d["diagnostics"] if "'q'" in x["message"]]
    col = "/* \u00e9\u00e9 */ void main() { F = vec4(1.0) + ".encode().__len__()
    check(q and q[0]["range"]["start"]["character"] == col, "utf-8 columns count bytes: %r" % q)
    c.shutdown()


@test
def malformed_frames_and_unknown_methods():
    c = server()
    c.send_raw(b"Content-Length: 7\r\n\r\nnotjson")             # not JSON
    c.send_raw(b"X-Nonsense\r\n\r\n")                            # a header line without ':'
    c.send_raw(b"Content-Type: text/plain\r\n\r\n")              # no Content-Length
    c.send_raw(b"Content-Length: abc\r\n\r\n")                   # not a number
    c.send(["a", "batch"])                                         # not an object
    c.send({"jsonrpc": "2.0", "id": {"no": 1}, "method": "shutdown"})  # an id that is neither
    c.send({"jsonrpc": "2.0", "method": 12})
    c.notify("$/unknownNotification", {})
    c.notify("workspace/notAThing", {})
    r = c.request("textDocument/notAThing", {})
    check(r.get("error", {}).get("code") == -32601, "an unknown request is MethodNotFound: %r" % r)
    r = c.request("textDocument/hover", {"textDocument": 5})
    check(r.get("error", {}).get("code") == -32602, "wrong params are InvalidParams: %r" % r)
    errors = [m for _, m in c.messages if "error" in m and m.get("id") is None]
    check(len(errors) >= 6, "each malformed frame is answered with an error of null id: %d" % len(errors))
    codes = {m["error"]["code"] for m in errors}
    check(-32700 in codes and -32600 in codes, "parse and invalid-request errors: %r" % codes)
    r, rc = c.shutdown()
    check(rc == 0, "still serving after malformed input")


@test
def out_of_order_and_cancelled():
    c = server()
    p = write("order/a.frag", BROKEN)
    u = c.open(p)
    pos = {"textDocument": {"uri": u}, "position": {"line": 2, "character": 14}}
    c.notify("$/cancelRequest", {"id": "later"})  # a cancellation that arrives before its request
    ids = [c.request_async("textDocument/hover", pos, id=i) for i in (7, "abc", 3)]
    c.request_async("textDocument/hover", pos, id="later")
    got = [c.wait_response(i) for i in reversed(ids)]
    check(all("result" in g for g in got), "every request answered, whatever order they are read in")
    r = c.wait_response("later")
    check(r.get("error", {}).get("code") == -32800, "a cancelled request is RequestCancelled: %r" % r)
    c.notify("$/cancelRequest", {"id": 12345})  # nothing to cancel: ignored
    c.shutdown()


@test
def lint_findings_match_the_cli():
    c = server()
    p = write("same/phong.frag", BROKEN)
    u = c.open(p)
    t, d = c.wait_diagnostics(u)
    cli = lint_json(p)
    got = sorted((x["range"]["start"]["line"] + 1, x["code"], x["message"]) for x in d["diagnostics"])
    want = sorted((x["line"], x["rule"], x["message"]) for x in cli)
    check(got == want, "the server's findings are lint's:\n  got  %r\n  want %r" % (got, want))
    sev = {x["code"]: x["severity"] for x in d["diagnostics"]}
    check(sev.get("compile") == 1 and sev.get("float-equality") == 3, "severities: %r" % sev)
    check(all(x["source"] == "shadercheck" for x in d["diagnostics"]), "source is shadercheck")
    check(d.get("version") == 1, "the publish carries the document version")
    # The unsaved text, not the file: fix it in the editor only.
    fixed = BROKEN.replace(" + undefinedThing", "").replace("if (s == 1.0) s = 0.5;", "")
    fixed = fixed.replace("pow(dot(Normal, viewPos), 32.0)", "pow(max(dot(Normal, viewPos), 0.0), 32.0)")
    c.change(p, 2, fixed)
    t, d = c.wait_diagnostics(u, lambda q: q.get("version") == 2)
    check(d["diagnostics"] == [], "the edited text lints clean although the file on disk does not: %r" % d)
    c.shutdown()


@test
def pairs_by_stem_and_config():
    c = server()
    write("pair/.shadercheck-lint.yaml", "rules:\n  float-equality: off\n")
    vs = write("pair/lit.vert", "#version 330 core\nlayout (location = 0) in vec3 aPos;\nout vec3 FragPos;\n"
               "void main() { FragPos = aPos; gl_Position = vec4(aPos, 1.0); }\n")
    fs = write("pair/lit.frag", "#version 330 core\nin vec3 fragPos;\nout vec4 F;\nuniform float k;\n"
               "void main() { if (k == 1.0) F = vec4(fragPos, 1.0); else F = vec4(0.0); }\n")
    u = c.open(fs)
    t, d = c.wait_diagnostics(u)
    codes = [x["code"] for x in d["diagnostics"]]
    check("interface-input-not-written" in codes, "paired with lit.vert on disk: %r" % codes)
    check("float-equality" not in codes, "the folder's .shadercheck-lint.yaml applies: %r" % codes)
    rel = [x for x in d["diagnostics"] if x["code"] == "interface-input-not-written"]
    check(rel and rel[0].get("relatedInformation") and rel[0]["relatedInformation"][0]["location"]["uri"] == uri(vs),
          "the note at the vertex output is relatedInformation: %r" % rel)
    # Open the vertex shader and rename its output in the editor: the fragment shader's
    # findings follow the unsaved text of its partner.
    uv = c.open(vs)
    c.wait_diagnostics(uv)
    c.wait(lambda: len(c.diagnostics(u)) >= 2, 30, "the fragment shader re-published with its opened partner")
    n = len(c.diagnostics(u))
    c.change(vs, 2, open(vs).read().replace("FragPos", "fragPos"))
    t, d = c.wait_diagnostics(u, after=n)
    check(not [x for x in d["diagnostics"] if x["code"] == "interface-input-not-written"],
          "the fragment shader is re-checked with its partner's unsaved text: %r" % d["diagnostics"])
    c.shutdown()


@test
def bad_config_and_close():
    c = server()
    write("badcfg/.shadercheck-lint.yaml", "rules:\n  float-equalty: off\n")
    p = write("badcfg/a.frag", "#version 330 core\nout vec4 F;\nvoid main() { F = vec4(1.0); }\n")
    u = c.open(p)
    t, d = c.wait_diagnostics(u)
    cfg = [x for x in d["diagnostics"] if x["code"].startswith("config")]
    check(cfg and ".shadercheck-lint.yaml:2" in cfg[0]["message"] and "float-equality" in cfg[0]["message"],
          "an invalid lint config is shown on the shader, naming the config's line: %r" % d)
    c.notify("textDocument/didClose", {"textDocument": {"uri": u}})
    t, d = c.wait_diagnostics(u, lambda q: "version" not in q)
    check(d["diagnostics"] == [], "closing a document clears its diagnostics")
    c.change(p, 9, "garbage")  # a change to a closed document: ignored
    r = c.request("textDocument/hover", {"textDocument": {"uri": u}, "position": {"line": 0, "character": 0}})
    check(r.get("result", 1) is None, "hover on a closed document: null")
    c.shutdown()


@test
def stage_fallbacks():
    c = server(options={"stages": {".fsh2": "fragment"}})
    u = c.open(write("stage/common.glsl", "float helper(float x) { return x; }\n"))
    t, d = c.wait_diagnostics(u)
    check([x["code"] for x in d["diagnostics"]] == ["stage"], "an unknown stage is one clear diagnostic: %r" % d)
    u = c.open(write("stage/lit.glsl", "#version 330 core\n#pragma shadercheck stage(fragment)\nout vec4 F;\n"
                     "void main() { F = gl_FragCoord.x * 0.5 == 0.3 ? vec4(1.0) : vec4(0.0); }\n"))
    t, d = c.wait_diagnostics(u)
    check([x["code"] for x in d["diagnostics"]] == ["float-equality"], "#pragma shadercheck stage(fragment): %r" % d)
    u = c.open(write("stage/x.fsh2", "#version 330 core\nout vec4 F;\nvoid main() { F = vec4(1.0) }\n"))
    t, d = c.wait_diagnostics(u)
    check("compile" in [x["code"] for x in d["diagnostics"]], "a suffix from the stages setting: %r" % d)
    c.shutdown()


@test
def incremental_utf16_edits():
    c = server()
    text = "#version 330 core\nout vec4 F;\n// \U0001F600 caf\u00e9\nvoid main() { F = vec4(1.0); }\n"
    p = write("inc/a.frag", text)
    u = c.open(p)
    c.wait_diagnostics(u)
    # Insert an undeclared name after "// 😀 café" on line 2: UTF-16 counts the emoji as 2.
    line2 = "// \U0001F600 caf\u00e9"
    col16 = len(line2.encode("utf-16-le")) // 2
    c.change(p, 2, " x", rng(2, col16, 2, col16))
    # Then replace `vec4(1.0)` with `vec4(1.0) + q` on line 3.
    at = "void main() { F = vec4(1.0)".__len__()
    c.change(p, 3, " + q", rng(3, at, 3, at))
    t, d = c.wait_diagnostics(u, lambda q: q.get("version") == 3)
    q = [x for x in d["diagnostics"] if "'q'" in x["message"]]
    check(q and q[0]["range"]["start"] == {"line": 3, "character": at + 3}, "the error is where the edit put q: %r" % d)
    # The whole text replaced, then a range past the end (clamped, never a crash).
    c.change(p, 4, "#version 330 core\nout vec4 F;\nvoid main() { F = vec4(1.0); }\n")
    c.change(p, 5, "", rng(99, 0, 120, 5))
    t, d = c.wait_diagnostics(u, lambda q: q.get("version") == 5)
    check(d["diagnostics"] == [], "clean after a whole-text change: %r" % d)
    c.shutdown()


@test
def no_stale_diagnostics_after_a_burst():
    c = server()
    p = write("burst/a.frag", "#version 330 core\nout vec4 F;\nvoid main() { F = vec4(1.0); }\n")
    u = c.open(p)
    c.wait_diagnostics(u)
    for v in range(2, 202):
        # Odd versions have an error, even ones do not; the last (201) has one.
        body = "F = vec4(1.0) + e%d;" % v if v % 2 else "F = vec4(1.0);"
        c.change(p, v, "#version 330 core\nout vec4 F;\nvoid main() { %s }\n" % body)
    t, d = c.wait_diagnostics(u, lambda q: q.get("version") == 201)
    c.pump(0.5)
    pubs = [q for _, q in c.diagnostics(u)]
    versions = [q.get("version") for q in pubs]
    check(versions == sorted(versions), "publishes come in version order: %r" % versions)
    check(pubs[-1]["version"] == 201 and "'e201'" in json.dumps(pubs[-1]), "the last publish is the last edit's")
    check(len(pubs) < 200, "queued edits are coalesced (%d publishes for 200 edits)" % len(pubs))
    c.shutdown()


@test
def ten_megabytes():
    c = server()
    body = "".join("    x += %d.0 * y; // filler line %d\n" % (i % 97, i) for i in range(250000))
    text = "#version 330 core\nout vec4 F;\nuniform float y;\nvoid main() {\n    float x = 0.0;\n" + body + \
           "    F = vec4(x) + oops;\n}\n"
    assert len(text) > 10_000_000
    p = write("big/big.frag", text)
    t0 = time.monotonic()
    u = c.open(p)
    t, d = c.wait_diagnostics(u, timeout=120)
    check(any("'oops'" in x["message"] for x in d["diagnostics"]), "the 10 MB file is checked: %r" % d["diagnostics"][:3])
    print("10 MB file: diagnostics after %.2f s" % (t - t0))
    # An edit at its end, incrementally: the server still answers.
    last = text.count("\n") - 2
    c.change(p, 2, "    F = vec4(x);", rng(last, 0, last, len("    F = vec4(x) + oops;")))
    t, d = c.wait_diagnostics(u, lambda q: q.get("version") == 2, timeout=120)
    check(not any("'oops'" in x["message"] for x in d["diagnostics"]), "the edit at the end applied")
    r, rc = c.shutdown(60)
    check(rc == 0, "shutdown after the 10 MB file")


@test
def hostile_shaders():
    c = server()
    files = sorted(os.path.join(SRC, "tests/e2e/shaders", f) for f in os.listdir(os.path.join(SRC, "tests/e2e/shaders")))
    deep = write("hostile/deep.frag", "#version 330 core\nout vec4 F;\nuniform float x;\nvoid main() { float y = " +
                 "+".join(["x"] * 100000) + "; F = vec4(y); }\n")
    lines = ["#version 330 core", "#define A0 x"] + ["#define A%d A%d+A%d" % (i, i - 1, i - 1) for i in range(1, 40)]
    bomb = write("hostile/bomb.frag", "\n".join(lines + ["uniform float x;", "out vec4 F;", "void main() { F = vec4(A39); }", ""]))
    nested = write("hostile/nested.frag", "#version 330 core\nout vec4 F;\nvoid main() { F = vec4(" + "(" * 50000 + "1.0" +
                   ")" * 50000 + "); }\n")
    binary = os.path.join(TMP, "hostile/binary.frag")
    with open(binary, "wb") as f:
        f.write(bytes(range(256)) * 64 + b"\xff\xfe\x00\x00")
    for p in files + [deep, bomb, nested, binary]:
        with open(p, "rb") as f:
            text = f.read().decode("utf-8", "replace")
        u = c.open(p, text)
        t, d = c.wait_diagnostics(u, timeout=60)
        check(isinstance(d["diagnostics"], list), os.path.basename(p) + ": diagnostics")
    for name in ("deep", "bomb"):
        d = c.diagnostics(uri(os.path.join(TMP, "hostile", name + ".frag")))[-1][1]
        check(any("beyond the linter's limits" in x["message"] for x in d["diagnostics"]), name + ": says why it was not compiled")
    r, rc = c.shutdown(60)
    check(rc == 0, "the server survived every hostile shader")


@test
def case_file_diagnostics():
    c = server()
    case = os.path.join(SRC, "cases/specular/specular-highlight.yaml")
    text = open(case).read()
    u = c.open(case, text, language="yaml")
    t, d = c.wait_diagnostics(u)
    check(d["diagnostics"] == [], "the shipped case is clean: %r" % d)
    lines = text.split("\n")
    lines.insert(1, "camra: {position: [1, 2, 3]}")
    lines.insert(2, "uniforms2: 1")
    edited = "\n".join(lines)
    c.change(case, 2, edited)
    t, d = c.wait_diagnostics(u, lambda q: q.get("version") == 2)
    camra = [x for x in d["diagnostics"] if x["code"] == "case-unknown-key" and "'camra'" in x["message"]]
    check(camra and "did you mean 'camera'" in camra[0]["message"] and camra[0]["range"]["start"]["line"] == 1,
          "unknown key with did-you-mean, on its line: %r" % d)
    edited = text.replace("uniforms:", "uniforms:\n  notAUniform: 1.0", 1).replace(
        "objectColor: [1.0, 0.5, 0.31]", "objectColor: [1.0, 0.5]")
    check(edited.count("notAUniform") == 1 and "[1.0, 0.5]\n" in edited, "the test's edit applies")
    c.change(case, 3, edited)
    t, d = c.wait_diagnostics(u, lambda q: q.get("version") == 3)
    codes = {x["code"]: x for x in d["diagnostics"]}
    check("case-uniform-undeclared" in codes, "a uniform the shaders never read: %r" % codes.keys())
    check("case-value-type" in codes, "a value that does not fit its uniform: %r" % codes.keys())
    ln = edited.split("\n").index("  notAUniform: 1.0")
    check(codes.get("case-uniform-undeclared", {}).get("range", {}).get("start", {}).get("line") == ln,
          "on the YAML's own line")
    other = write("notcase/compose.yaml", "services: {a: {image: x}}\n")
    u2 = c.open(other, language="yaml")
    t, d = c.wait_diagnostics(u2)
    check(d["diagnostics"] == [], "YAML that is no case file gets nothing: %r" % d)
    c.shutdown()


@test
def hover_and_code_actions():
    c = server(init=False)
    c.initialize(SRC)
    frag = os.path.join(SRC, "shaders/specular.frag")
    text = open(frag).read()
    u = c.open(frag, text)
    c.wait_diagnostics(u)
    lines = text.split("\n")
    ln = next(i for i, l in enumerate(lines) if l.startswith("uniform") and "lightPos" in l)
    r = c.request("textDocument/hover", {"textDocument": {"uri": u},
                                         "position": {"line": ln, "character": lines[ln].index("lightPos") + 2}})
    md = (r.get("result") or {}).get("contents", {}).get("value", "")
    check("specular-highlight" in md and "lightPos" in md, "hover lists each case's value: %r" % md)
    r = c.request("textDocument/hover", {"textDocument": {"uri": u}, "position": {"line": 0, "character": 1}})
    check(r.get("result") is None, "no hover off a uniform")
    version = [1]

    def fix_round_trip(before, rule):
        """Edit in the mistake `before` holds, take the rule's preferred fix, check it silences the rule."""
        version[0] += 1
        c.change(frag, version[0], before)
        v = version[0]
        t, d = c.wait_diagnostics(u, lambda q: q.get("version") == v)
        found = [x for x in d["diagnostics"] if x["code"] == rule]
        check(found, "the edit draws %s: %r" % (rule, d))
        found = found[:1]  # the first: its preferred fix is the whole repair
        r = c.request("textDocument/codeAction", {"textDocument": {"uri": u},
                                                  "range": found[0]["range"] if found else rng(0, 0, 0, 0),
                                                  "context": {"diagnostics": found}})
        acts = r.get("result") or []
        check(acts and acts[0]["isPreferred"], "a preferred quick fix for %s: %r" % (rule, acts))
        if not acts:
            return
        edit = acts[0]["edit"]["changes"][u][0]
        ls = before.split("\n")
        line = ls[edit["range"]["start"]["line"]]
        s, e = edit["range"]["start"]["character"], edit["range"]["end"]["character"]
        ls[edit["range"]["start"]["line"]] = line[:s] + edit["newText"] + line[e:]
        fixed = "\n".join(ls)
        version[0] += 1
        c.change(frag, version[0], fixed)
        v = version[0]
        t, d = c.wait_diagnostics(u, lambda q: q.get("version") == v)
        check(not [x for x in d["diagnostics"] if x["code"] == rule], "the fix silences %s: %r" % (rule, fixed))

    unclamped = text.replace("max(dot(viewDir, reflectDir), 0.0)", "dot(viewDir, reflectDir)")
    check(unclamped != text, "the shipped specular.frag clamps its pow base (the test edits that)")
    fix_round_trip(unclamped, "pow-unclamped-base")
    unnormalized = text.replace("normalize(lightPos - FragPos)", "lightPos - FragPos")
    check(unnormalized != text, "the shipped specular.frag normalizes lightDir (the test edits that)")
    fix_round_trip(unnormalized, "unnormalized-direction")
    c.shutdown()


sys.exit(T.finish())
