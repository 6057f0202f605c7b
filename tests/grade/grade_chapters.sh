# The chapters are the specification (Lighting maps, Light casters, Multiple lights): a
# student whose shaders follow them gets every point of assignments/advanced-lighting.yaml,
# under the chapter programs' own file names (4.1.lighting_maps.vs ...) and with what the
# chapters allow (tests/grade/chapters/make_chapters.py); so do the reference shaders. A class
# with one student per classic mistake of these chapters loses points on the right exercise
# only, and each one's failing visible case names the mistake's term.
source "$SOURCE_DIR/tests/e2e/lib.sh"
C="$SOURCE_DIR/tests/grade/chapters"
python3 "$C/make_chapters.py" --check || fail "tests/grade/chapters is out of date: run make_chapters.py"
mkdir -p "$TMP/class/chapters" "$TMP/class/variants" "$TMP/class/reference"
cp "$C"/chapters/* "$TMP/class/chapters/"
cp "$C"/variants/* "$TMP/class/variants/"
for e in lighting_maps_diffuse lighting_maps_specular light_casters_directional light_casters_point light_casters_spot \
         light_casters_spot_soft multiple_lights; do
  cp "$SOURCE_DIR/shaders/lighting_maps.vert" "$TMP/class/reference/$e.vert"
  cp "$SOURCE_DIR/shaders/$e.frag" "$TMP/class/reference/$e.frag"
done

# One classic mistake per student, each in one file of an otherwise chapter-faithful submission:
# NAME|FILE|SED EXPRESSION|EXERCISE|TERM the failing visible case must name first
mistakes=(
  "texcoords-swapped|4.1.lighting_maps.vs|s/TexCoords = aTexCoords;/TexCoords = aTexCoords.yx;/|lighting_maps_diffuse|texture-coordinates"
  "texcoords-flipped|4.2.lighting_maps.fs|s/texture(material.specular, TexCoords)/texture(material.specular, vec2(TexCoords.x, 1.0 - TexCoords.y))/|lighting_maps_specular|texture-coordinates"
  "diffuse-map-ignored|4.1.lighting_maps.fs|s/light.diffuse \* diff \* vec3(texture(material.diffuse, TexCoords))/light.diffuse * diff/|lighting_maps_diffuse|diffuse-map"
  "specular-map-ignored|4.2.lighting_maps.fs|s/spec \* vec3(texture(material.specular, TexCoords))/spec * vec3(1.0)/|lighting_maps_specular|specular-map"
  "specular-from-diffuse-map|4.2.lighting_maps.fs|s/texture(material.specular, TexCoords)/texture(material.diffuse, TexCoords)/|lighting_maps_specular|specular-map"
  "direction-not-negated|5.1.light_casters.fs|s/normalize(-light.direction)/normalize(light.direction)/|light_casters_directional|light-direction"
  "attenuation-swapped|5.2.light_casters.fs|s/light.linear \* distance +/light.quadratic * distance +/;s/light.quadratic \* (distance \* distance)/light.linear * (distance * distance)/|light_casters_point|attenuation"
  "attenuation-not-applied|5.2.light_casters.fs|/diffuse  \*= attenuation;/d|light_casters_point|attenuation"
  "cutoff-wrong-way|5.3.light_casters.fs|s/if (theta > light.cutOff)/if (theta < light.cutOff)/|light_casters_spot|spotlight-cutoff"
  "cutoff-as-angle|5.3.light_casters.fs|s/if (theta > light.cutOff)/if (theta > acos(light.cutOff))/|light_casters_spot|spotlight-cutoff"
  "epsilon-reversed|5.4.light_casters.fs|s/float epsilon   = light.cutOff - light.outerCutOff;/float epsilon   = light.outerCutOff - light.cutOff;/|light_casters_spot_soft|spotlight-edge"
  "intensity-not-clamped|5.4.light_casters.fs|s/clamp((theta - light.outerCutOff) \/ epsilon, 0.0, 1.0)/(theta - light.outerCutOff) \/ epsilon/|light_casters_spot_soft|spotlight-edge"
  "loop-off-by-one|6.multiple_lights.fs|s/i < NR_POINT_LIGHTS;/i < NR_POINT_LIGHTS - 1;/|multiple_lights|lights"
  "spotlight-left-out|6.multiple_lights.fs|s/    result += CalcSpotLight(spotLight, norm, FragPos, viewDir);//|multiple_lights|lights"
)
for m in "${mistakes[@]}"; do
  IFS='|' read -r name file expr ex term <<<"$m"
  cp -r "$TMP/class/chapters" "$TMP/class/$name"
  sed -i "$expr" "$TMP/class/$name/$file"
  cmp -s "$C/chapters/$file" "$TMP/class/$name/$file" && fail "$name: the edit changed nothing in $file"
done
sed "s|\.\./cases/|$SOURCE_DIR/cases/|" "$SOURCE_DIR/assignments/advanced-lighting.yaml" >"$TMP/advanced.yaml"

expect_status 0 "$SHADERCHECK" grade "$TMP/advanced.yaml" --submissions "$TMP/class" --out "$TMP/g" --jobs 2 --timeout 20
printf '%s\n' "${mistakes[@]}" >"$TMP/mistakes.txt"
python3 - "$TMP/g" "$TMP/mistakes.txt" <<'PY' || fail "chapters or mistakes"
import csv, json, os, sys
g = sys.argv[1]
rows = {r["student"]: r for r in csv.DictReader(open(os.path.join(g, "gradebook.csv"), newline=""))}
res = json.load(open(os.path.join(g, "results.json")))
S = {s["name"]: s for s in res["students"]}
def maximum(student, ex=None):
    return sum(c["max_points"] if "max_points" in c else c.get("points_possible", 0)
               for e in S[student]["exercises"] if ex is None or e["name"] == ex for c in e["cases"])
full = float(rows["reference"]["total"])
for who in ("reference", "chapters", "variants"):
    assert float(rows[who]["total"]) == full, (who, "must get full marks", rows[who], rows["reference"])
    for e in S[who]["exercises"]:
        assert e["interface"] == [], (who, e["name"], e["interface"])
        for c in e["cases"]:
            assert c["verdict"] == "pass", (who, e["name"], c["name"], c["verdict"], c.get("reason"))
problems = []
for line in open(sys.argv[2]).read().splitlines():
    name, _, _, ex, term = line.split("|")
    r = rows[name]
    lost = [k for k in r if k not in ("student", "total") and float(r[k]) < float(rows["reference"][k])]
    if lost != [ex]:
        problems.append(f"{name}: loses points on {lost}, expected only {ex}")
        continue
    failing = [c for e in S[name]["exercises"] if e["name"] == ex for c in e["cases"]
               if c["verdict"] != "pass" and c.get("visibility", "visible") == "visible"]
    if not failing:
        problems.append(f"{name}: no visible case of {ex} fails")
        continue
    for c in failing:
        cause = c.get("cause") or {}
        if cause.get("term") != term:
            problems.append(f"{name}: {c['name']} names {cause.get('term')!r} ({cause.get('message', '')[:160]}), expected {term}")
assert not problems, "\n".join(problems)
PY
grep -qF "likely cause (attenuation)" "$TMP/g/students/attenuation-not-applied/report.md" || fail "report.md lacks the cause"
echo "ok: the chapters get full marks; each classic mistake loses points on its exercise and is named"
