#version 330 core
// Loops llvmpipe runs in full (a few thousand iterations in all), and bounds the rule
// cannot know: no finding.
out vec4 FragColor;
uniform float step_;
uniform int count;
uniform sampler2D image;
#define RADIUS 8
#define COARSE 100
const float kWeights[5] = float[5](0.227, 0.195, 0.122, 0.054, 0.016);

// A blur kernel from -RADIUS to RADIUS: 17 taps.
float blur() {
    float x = 0.0;
    for (int i = -RADIUS; i <= RADIUS; ++i) { x += step_ * float(i); }
    return x;
}
// An array's length is a small constant.
float weights() {
    float x = 0.0;
    for (int i = 0; i < kWeights.length(); ++i) { x += kWeights[i]; }
    return x;
}
// A large bound with a large literal step: 1000 iterations.
float coarse_literal_step() {
    float x = 0.0;
    for (int i = 0; i < 1000000; i += 1000) { x += step_; }
    return x;
}
// The same with a #define step: 1000 iterations.
float coarse_define_step() {
    float x = 0.0;
    for (int i = 0; i < 100000; i += COARSE) { x += step_; }
    return x;
}
// uint counter, step 100u: 1000 iterations.
float coarse_uint_step() {
    float x = 0.0;
    for (uint i = 0u; i < 100000u; i += 100u) { x += step_; }
    return x;
}
// A float parameter sweep over [0, 1) in 1000 steps.
float float_sweep() {
    float x = 0.0;
    for (float t = 0.0; t < 1.0; t += 0.001) { x += t; }
    return x;
}
// Counting down to zero: a small start, bound 0.
float count_down() {
    float x = 0.0;
    for (int i = 8; i > 0; --i) { x += step_; }
    return x;
}
// An exact count with !=.
float not_equal_count() {
    float x = 0.0;
    for (int i = 0; i != 16; ++i) { x += step_; }
    return x;
}
// Doubling with a shift: 20 iterations up to a million.
float shift_step() {
    float x = 0.0;
    for (int i = 1; i < 1000000; i <<= 1) { x += step_; }
    return x;
}
// A bound from a uniform times a constant: unknown, not judged.
float uniform_scaled_bound() {
    float x = 0.0;
    for (int i = 0; i < count * 4; ++i) { x += step_; }
    return x;
}
// A bound from the texture's size: unknown until run time.
float texture_row() {
    float x = 0.0;
    int w = textureSize(image, 0).x;
    for (int i = 0; i < w; ++i) { x += texelFetch(image, ivec2(i, 0), 0).r; }
    return x;
}
// Compared with another variable, not a constant.
float two_counters() {
    float x = 0.0;
    int end = count + 2;
    for (int i = 0; i < end; ++i) { x += step_; }
    return x;
}
// A constant expression that folds below the limit: 100000 / 50 = 2000.
float folded_small() {
    float x = 0.0;
    for (int i = 0; i < 100000 / 50; ++i) { x += step_; }
    return x;
}

void main()
{
    FragColor = vec4(blur() + weights() + coarse_literal_step() + coarse_define_step() + coarse_uint_step() +
                     float_sweep() + count_down() + not_equal_count() + shift_step() + uniform_scaled_bound() +
                     texture_row() + two_counters() + folded_small());
}
