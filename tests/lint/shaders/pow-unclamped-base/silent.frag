#version 330 core
// pow() bases that are clamped, non-negative by construction, or whose range only the
// application knows: no finding.
in vec3 Normal;
in vec3 FragPos;
in vec2 TexCoords;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform float shininess;
uniform float roughness;
uniform float gamma;
uniform sampler2D tex;
out vec4 FragColor;

float clamped_max(vec3 v, vec3 r) { return pow(max(dot(v, r), 0.0), shininess); }
float clamped_clamp(vec3 v, vec3 r) { return pow(clamp(dot(v, r), 0.0, 1.0), shininess); }
float clamped_abs(vec3 v, vec3 r) { return pow(abs(dot(v, r)), shininess); }
float two_line_phong(vec3 v, vec3 r) {
    float s = dot(v, r);
    s = max(s, 0.0);
    return pow(s, shininess);
}
float clamped_in_both_branches(vec3 v, vec3 r, bool b) {
    float s;
    if (b) s = max(dot(v, r), 0.0);
    else s = 0.5;
    return pow(s, 4.0);
}
float squared_length(vec3 v) { return pow(dot(v, v), 0.5); }
float length_based(vec3 v) { return pow(length(v), 2.0); }
float distance_based(vec3 a, vec3 b) { return pow(distance(a, b), 2.0); }
float exponential(float x) { return pow(exp(x), 0.5) + pow(sqrt(abs(x)), 3.0); }
vec3 gamma_of_texel() { return pow(texture(tex, TexCoords).rgb, vec3(1.0 / gamma)); }
float uniform_base() { return pow(roughness, 4.0); }
float input_base() { return pow(TexCoords.x, 2.0); }
float parameter_base(float p) { return pow(p, 2.0); }
float schlick(float cosTheta) { return pow(1.0 - max(cosTheta, 0.0), 5.0); }
float schlick_clamped(float cosTheta) { return pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0); }
float smooth_step(float x) { return pow(smoothstep(0.0, 1.0, x), 2.0); }
float constant_base() { return pow(2.0, 3.0); }
float clamped_after_loop(vec3 v, vec3 r) {
    float x = 0.0;
    for (int i = 0; i < 3; ++i) x = dot(v, r);
    x = max(x, 0.0);
    return pow(x, 2.0);
}
float assigned_clamped_each_time(vec3 v, vec3 r) {
    float x = max(dot(v, r), 0.0);
    x = clamp(x * 2.0, 0.0, 1.0);
    return pow(x, 2.0);
}
vec3 clamped_vector(vec3 c) { return pow(max(c, vec3(0.0)), vec3(2.2)); }
float schlick_of_cosine(float cosTheta) { return pow(1.0 - cosTheta, 5.0); }  // a cosine is <= 1
float guarded_difference(float rnd, float threshold) {
    if (rnd >= threshold && threshold < 1.0) return pow((rnd - threshold) / (1.0 - threshold), 16.0);
    return 0.0;
}
float half_lambert(vec3 n, vec3 l) { return pow(0.4 * dot(n, l) + 0.6, 2.0); }  // >= 0.2
float guarded_base(vec3 v, vec3 r) {
    float spec = dot(v, r);
    if (spec > 0.0) return pow(spec, 16.0);
    float cone = dot(v, r);
    return cone > 0.9 ? pow(cone, 8.0) : 0.0;
}
float early_return(vec3 v, vec3 r, float cutoff) {
    float cosrad = dot(v, r);
    if (cosrad <= cutoff || cutoff < 0.0) return 0.0;  // below here cosrad > cutoff
    return pow(cosrad, 8.0);
}
float sphere_map(vec3 r) {
    vec3 d = reflect(normalize(r), vec3(0.0, 0.0, 1.0));
    return sqrt(pow(d.z + 1.0, 2.0));  // a unit vector's component is >= -1
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 l = normalize(lightPos - FragPos);
    vec3 v = normalize(viewPos - FragPos);
    vec3 r = reflect(-l, n);
    float total = clamped_max(v, r) + clamped_clamp(v, r) + clamped_abs(v, r) + two_line_phong(v, r) +
                  clamped_in_both_branches(v, r, n.x > 0.0) + squared_length(n) + length_based(l) +
                  distance_based(lightPos, FragPos) + exponential(n.x) + gamma_of_texel().r + uniform_base() +
                  input_base() + parameter_base(n.y) + schlick(dot(n, v)) + schlick_clamped(dot(n, v)) +
                  smooth_step(n.z) + constant_base() + clamped_after_loop(v, r) + assigned_clamped_each_time(v, r) +
                  clamped_vector(n).x + schlick_of_cosine(dot(n, v)) + guarded_difference(n.x, 0.99) + sphere_map(v) +
                  half_lambert(n, l) + guarded_base(v, r) + early_return(v, r, 0.9);
    FragColor = vec4(vec3(total), 1.0);
}
