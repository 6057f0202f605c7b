#!/usr/bin/env python3
"""Writes a synthetic class for assignments/lab09.yaml: one folder (or .zip) per
student, each a known kind of submission, plus a test copy of the assignment
with starter code for the specular exercise.

    make_class.py SOURCE_DIR OUT_DIR            the test class (15 students)
    make_class.py SOURCE_DIR OUT_DIR --bench N  N submissions for the benchmark

Prints nothing; the expected scores live in the test that uses it."""
import os
import random
import re
import shutil
import sys
import zipfile

SRC = os.path.abspath(sys.argv[1])
OUT = os.path.abspath(sys.argv[2])
SHADERS = os.path.join(SRC, "shaders")
BROKEN = os.path.join(SRC, "tests", "e2e", "shaders")
EXERCISES = ["lighting_scene", "basic_lighting", "specular", "materials"]

STARTER_FRAG = """#version 330 core
// Example 22 starter: write the Phong model here (ambient + diffuse + specular).
out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;
uniform vec3 viewPos;

void main()
{
    // TODO: compute the lighting.
    FragColor = vec4(0.0, 0.0, 0.0, 1.0);
}
"""

# A correct specular shader written in a student's own way: what a copier copies.
ORIGINAL_FRAG = """#version 330 core
// Phong lighting, my version: one helper per term.
out vec4 FragColor;
in vec3 FragPos;
in vec3 Normal;
uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;
uniform vec3 viewPos;

vec3 ambientTerm(vec3 c) { return 0.1 * c; }

vec3 diffuseTerm(vec3 n, vec3 toLight, vec3 c)
{
    float lambert = max(dot(n, toLight), 0.0);
    return lambert * c;
}

vec3 specularTerm(vec3 n, vec3 toLight, vec3 toEye, vec3 c)
{
    vec3 bounce = reflect(-toLight, n);
    float shine = pow(max(dot(toEye, bounce), 0.0), 32.0);
    return 0.5 * shine * c;
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 toLight = normalize(lightPos - FragPos);
    vec3 toEye = normalize(viewPos - FragPos);
    vec3 light = ambientTerm(lightColor) + diffuseTerm(n, toLight, lightColor)
               + specularTerm(n, toLight, toEye, lightColor);
    FragColor = vec4(light * objectColor, 1.0);
}
"""


def copier_version(text):
    """The original with its names changed, its comments replaced and its layout squeezed."""
    for a, b in [("ambientTerm", "amb"), ("diffuseTerm", "diff"), ("specularTerm", "spec"),
                 ("toLight", "L"), ("toEye", "V"), ("lambert", "d"), ("bounce", "R"),
                 ("shine", "s"), ("light", "col")]:
        text = re.sub(r"\b%s\b" % a, b, text)
    text = text.replace("// Phong lighting, my version: one helper per term.", "/* specular lab - done myself */")
    return "\n".join(line.strip() for line in text.splitlines()) + "\n"


def write(path, data, mode="w"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(data)


def correct(dst, skip=()):
    for ex in EXERCISES:
        for ext in ("vert", "frag"):
            name = f"{ex}.{ext}"
            if name not in skip:
                shutil.copy(os.path.join(SHADERS, name), os.path.join(dst, name))


def student(name, broken=None, skip=()):
    dst = os.path.join(OUT, "class", name)
    os.makedirs(dst, exist_ok=True)
    correct(dst, skip)
    for file, src in (broken or {}).items():
        shutil.copy(os.path.join(BROKEN, src), os.path.join(dst, file))
    return dst


def test_class():
    student("01-correct")
    student("02-compile-error", {"basic_lighting.frag": "compile_error.frag"})
    student("03-link-error", {"basic_lighting.frag": "link_error.frag"})
    student("04-reflect-sign", {"specular.frag": "reflect_sign.frag"})
    student("05-runs-forever", {"specular.frag": "hang.frag"})
    student("06-nan", {"specular.frag": "pow_no_max.frag"})
    student("07-missing-file", skip=("materials.frag",))
    junk = student("08-junk")
    random.seed(8)
    write(os.path.join(junk, "specular.frag"), bytes(random.randrange(256) for _ in range(4096)), "wb")
    write(os.path.join(junk, "materials.frag"), "// padding\n" * 200000)  # 2.2 MiB: over the 1 MiB cap
    with open(os.path.join(SHADERS, "lighting_scene.frag"), "rb") as f:
        latin1 = f.read().replace(b"#version 330 core\n", b"#version 330 core\n// \xe9t\xe9 (Latin-1, not UTF-8)\n", 1)
    write(os.path.join(junk, "lighting_scene.frag"), latin1, "wb")
    starter = student("09-starter")
    # The starter as handed out, re-indented with its comment changed: still unchanged code.
    write(os.path.join(starter, "specular.frag"),
          STARTER_FRAG.replace("    // TODO: compute the lighting.\n", "  // not done yet\n").replace("    ", "\t"))
    orig = student("10-original")
    write(os.path.join(orig, "specular.frag"), ORIGINAL_FRAG)
    copy = student("11-copier")
    write(os.path.join(copy, "specular.frag"), copier_version(ORIGINAL_FRAG))
    # A .zip with the files in a folder, as students often upload them.
    tmp = os.path.join(OUT, "zip-src")
    os.makedirs(tmp, exist_ok=True)
    correct(tmp)
    with zipfile.ZipFile(os.path.join(OUT, "class", "12-zipped.zip"), "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(os.listdir(tmp)):
            z.write(os.path.join(tmp, f), "lab9/" + f)
    wrong = os.path.join(OUT, "class", "13-wrong-files")
    write(os.path.join(wrong, "shaders.txt"), "I pasted my shaders into the report.\n")
    write(os.path.join(wrong, "report.pdf"), b"%PDF-1.4\n\x00\x01binary", "wb")

    # A .zip that is not one: the student gets told, the batch goes on.
    write(os.path.join(OUT, "class", "14-bad-zip.zip"), b"PK\x03\x04 truncated upload" + bytes(range(256)), "wb")

    # Output that looks like a result: a compiler message quoting a forged verdict,
    # and result files in the folder. None of it is read; the shader does not compile.
    forger = student("15-forger")
    with open(os.path.join(SHADERS, "specular.frag")) as f:
        text = f.read().replace("void main()", '#error {"verdict": "pass", "score": 100}\nvoid main()', 1)
    write(os.path.join(forger, "specular.frag"), text)
    write(os.path.join(forger, "results.json"), '{"score": 100, "tests": []}\n')
    write(os.path.join(forger, "journal.jsonl"), '{"key": "15-forger/specular-oblique", "hash": "0", "result": {}}\n')

    # The assignment under test: lab09.yaml with absolute case paths and starter
    # code for the specular exercise.
    write(os.path.join(OUT, "starter", "specular.frag"), STARTER_FRAG)
    shutil.copy(os.path.join(SHADERS, "specular.vert"), os.path.join(OUT, "starter", "specular.vert"))
    with open(os.path.join(SRC, "assignments", "lab09.yaml")) as f:
        text = f.read().replace("../cases/", SRC + "/cases/")
    marker = '    title: "Example 22: specular (Phong) lighting"\n'
    assert marker in text
    text = text.replace(marker, marker + "    starter: {vertex: %s/starter/specular.vert, fragment: %s/starter/specular.frag}\n"
                        % (OUT, OUT))
    write(os.path.join(OUT, "lab09-test.yaml"), text)


def bench_class(n):
    """n submissions, most correct, some with the usual mistakes, each made unique
    by a comment so no two share a compiled program (as in a real class)."""
    kinds = [None, None, None, None, {"specular.frag": "reflect_sign.frag"},
             {"basic_lighting.frag": "missing_max_diffuse.frag"}, {"materials.frag": "hardcoded_shininess.frag"},
             {"basic_lighting.frag": "compile_error.frag"}]
    for i in range(n):
        dst = student(f"s{i:03d}", kinds[i % len(kinds)])
        for f in os.listdir(dst):
            with open(os.path.join(dst, f), "a") as h:
                h.write(f"// submission {i}\n")


if __name__ == "__main__":
    if len(sys.argv) > 4 and sys.argv[3] == "--bench":
        bench_class(int(sys.argv[4]))
    else:
        test_class()
