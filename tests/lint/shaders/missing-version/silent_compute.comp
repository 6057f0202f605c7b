#version 430 core
// A compute shader with its version.
layout (local_size_x = 8, local_size_y = 8) in;
layout (rgba8, binding = 0) uniform writeonly image2D uOutput;
void main()
{
    imageStore(uOutput, ivec2(gl_GlobalInvocationID.xy), vec4(1.0));
}
