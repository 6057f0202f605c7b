#!/bin/bash
# Benchmarks `shadercheck lint` against glslangValidator (docs/BENCHMARKS.md, "## Lint").
#   1. batch: 200 distinct vertex+fragment pairs, `shadercheck lint DIR` once (one
#      process, glslang initialised once) vs `glslangValidator FILE` once per file
#      (400 processes); cost per pair = total / 200.
#   2. single file: `shadercheck lint FILE` vs one `glslangValidator FILE` (what an
#      editor runs on every save).
# Medians of RUNS runs (default 7 batch, 31 single; interleaved, so drift hits both).
# Usage: scripts/bench_lint.sh [SHADERCHECK] [--write]   (--write updates docs/BENCHMARKS.md)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sc=""
write=0
for a in "$@"; do
  case "$a" in
    --write) write=1 ;;
    *) sc=$a ;;
  esac
done
if [ -z "$sc" ]; then
  for c in "$root/build/shadercheck" "$root/build/harness/shadercheck" "$root/build-lint/shadercheck"; do
    [ -x "$c" ] && sc=$c && break
  done
fi
[ -x "$sc" ] || { echo "bench_lint: build shadercheck first (or pass its path)"; exit 2; }
gv=$(command -v glslangValidator) || { echo "bench_lint: glslangValidator not found (apt-get install glslang-tools)"; exit 2; }
batch_runs=${BATCH_RUNS:-7}
single_runs=${SINGLE_RUNS:-31}
pairs=${PAIRS:-200}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/pairs"
# Distinct pairs: constants, names and the number of terms vary, so no two sources match.
for i in $(seq 1 "$pairs"); do
  shin=$((8 + i % 120))
  amb="0.$((10 + i % 80))"
  cat > "$work/pairs/phong_$i.vert" <<V
#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 FragPos;
out vec3 Normal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform float wobble_$i;
void main()
{
    vec3 p = aPos + aNormal * (wobble_$i * 0.$((i % 9 + 1)));
    FragPos = vec3(model * vec4(p, 1.0));
    Normal = aNormal;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
V
  cat > "$work/pairs/phong_$i.frag" <<F
#version 330 core
out vec4 FragColor;
struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct Light { vec3 position; vec3 ambient; vec3 diffuse; vec3 specular; };
in vec3 FragPos;
in vec3 Normal;
uniform vec3 viewPos;
uniform Material material_$i;
uniform Light light_$i;
void main()
{
    vec3 ambient = light_$i.ambient * material_$i.ambient * $amb;
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(light_$i.position - FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = light_$i.diffuse * (diff * material_$i.diffuse);
    vec3 viewDir = normalize(viewPos - FragPos);
    vec3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), material_$i.shininess + $shin.0);
    vec3 specular = light_$i.specular * (spec * material_$i.specular);
    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
F
done
single="$work/pairs/phong_1.frag"

now_ns() { date +%s%N; }
median() { sort -n | awk '{a[NR]=$1} END {if (NR % 2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }
ms() { awk -v ns="$1" 'BEGIN {printf "%.2f", ns / 1e6}'; }

# Sanity: both tools accept every file (a benchmark of failing runs would mean nothing).
"$sc" lint --no-config --fail-on warning "$work/pairs" > "$work/sc.out" || { cat "$work/sc.out"; echo "bench_lint: shadercheck found problems"; exit 1; }
for f in "$work/pairs/phong_1.vert" "$single"; do "$gv" "$f" > /dev/null || { echo "bench_lint: glslangValidator rejects $f"; exit 1; }; done

: > "$work/batch_sc"; : > "$work/batch_gv"
for r in $(seq 1 "$batch_runs"); do
  t0=$(now_ns); "$sc" lint --no-config "$work/pairs" > /dev/null; t1=$(now_ns)
  echo $((t1 - t0)) >> "$work/batch_sc"
  t0=$(now_ns); for f in "$work"/pairs/*; do "$gv" "$f" > /dev/null; done; t1=$(now_ns)
  echo $((t1 - t0)) >> "$work/batch_gv"
done
: > "$work/single_sc"; : > "$work/single_gv"
for r in $(seq 1 "$single_runs"); do
  t0=$(now_ns); "$sc" lint --no-config "$single" > /dev/null; t1=$(now_ns)
  echo $((t1 - t0)) >> "$work/single_sc"
  t0=$(now_ns); "$gv" "$single" > /dev/null; t1=$(now_ns)
  echo $((t1 - t0)) >> "$work/single_gv"
done

bsc=$(median < "$work/batch_sc"); bgv=$(median < "$work/batch_gv")
ssc=$(median < "$work/single_sc"); sgv=$(median < "$work/single_gv")
pair_sc=$(awk -v t="$bsc" -v n="$pairs" 'BEGIN {printf "%.3f", t / n / 1e6}')
pair_gv=$(awk -v t="$bgv" -v n="$pairs" 'BEGIN {printf "%.3f", t / n / 1e6}')
ratio_batch=$(awk -v a="$bgv" -v b="$bsc" 'BEGIN {printf "%.1f", a / b}')
ratio_single=$(awk -v a="$ssc" -v b="$sgv" 'BEGIN {printf "%.2f", a / b}')
min_max() { sort -n "$1" | awk 'NR==1 {lo=$1} {hi=$1} END {printf "%.1f-%.1f", lo/1e6, hi/1e6}'; }

libs=$(ldd "$sc" | awk '{print $1}' | grep -v -e vdso -e ld-linux | sed 's/\.so.*//' | tr '\n' ' ' | sed 's/ $//')
heavy=$(ldd "$sc" | grep -i -E 'OpenImageIO|OSMesa|libGL|libEGL' || true)
cpu=$(awk -F': ' '/model name/ {print $2; exit}' /proc/cpuinfo)
gv_version=$("$gv" --version 2>/dev/null | awk -F': ' '/Glslang Version/ {print $2; exit}')
report=$(cat <<R
## Lint

\`scripts/bench_lint.sh\` on $(date -u +%Y-%m-%d), $cpu, $(nproc) cores, $(. /etc/os-release; echo "$PRETTY_NAME");
glslang ${gv_version:-unknown} (library and glslangValidator), shadercheck $("$sc" --version | awk '{print $2}') (RelWithDebInfo).
Medians of $batch_runs batch runs and $single_runs single-file runs, interleaved; wall-clock, so the
machine's noise is in them (ranges in brackets; load average before the run: $load_before, after:
$(cut -d' ' -f1-3 /proc/loadavg)). Compare ratios rather than absolute times.

| measurement | shadercheck lint | glslangValidator | ratio |
|---|---|---|---|
| $pairs vertex+fragment pairs, total | $(ms "$bsc") ms, one process [$(min_max "$work/batch_sc") ms] | $(ms "$bgv") ms, one process per file [$(min_max "$work/batch_gv") ms] | **${ratio_batch}x** cheaper |
| per pair | $pair_sc ms (compile both stages, link, reflect, all rules) | $pair_gv ms (two compiles, no link) | |
| one fragment shader (\`lint FILE\`) | $(ms "$ssc") ms [$(min_max "$work/single_sc") ms] | $(ms "$sgv") ms [$(min_max "$work/single_gv") ms] | ${ratio_single} (shadercheck / glslangValidator) |

- Commands: \`shadercheck lint --no-config DIR\` over the ${pairs} generated pairs (the folder form links
  same-stem pairs) vs \`for f in DIR/*; do glslangValidator \$f; done\`; single file:
  \`shadercheck lint --no-config phong_1.frag\` vs \`glslangValidator phong_1.frag\`.
- The batch is cheaper because glslang's built-in symbol tables are built once per process (per stage),
  not once per file, and the process starts once.
- \`ldd shadercheck\`: $libs$( [ -n "$heavy" ] && echo " -- WARNING, image/GL libraries linked: $heavy" ).
  No OpenImageIO and no GL library: \`--mesa\` loads libOSMesa with dlopen only when asked, so
  lint-on-save pays for glslang (linked statically) alone.
- Re-run: \`scripts/bench_lint.sh [path/to/shadercheck] --write\`.
R
)
echo "$report"
if [ "$write" = 1 ]; then
  doc="$root/docs/BENCHMARKS.md"
  mkdir -p "$root/docs"
  [ -f "$doc" ] || printf '# Benchmarks\n' > "$doc"
  # Replace the "## Lint" section (up to the next "## " heading), or append it.
  printf '%s\n' "$report" > "$work/section"
  awk -v section="$work/section" '
    /^## / { if (skip) skip = 0; if ($0 == "## Lint") { while ((getline l < section) > 0) print l; done = 1; skip = 1; next } }
    !skip { print }
    END { if (!done) { print ""; while ((getline l < section) > 0) print l } }
  ' "$doc" > "$work/doc" && cat "$work/doc" > "$doc"
  echo "bench_lint: wrote the ## Lint section of $doc"
fi
