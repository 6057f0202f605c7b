#version 430 core
// Linted with fires_program_forms.frag: a uniform no stage reads is dropped by GL.
layout (location = 0) in vec3 aPos;
uniform mat4 mvp;
uniform float gamma = 2.2; // EXPECT: warning@:15 unused-uniform "uniform 'gamma' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
layout (location = 3) uniform float exposure; // EXPECT: warning@:37 unused-uniform "uniform 'exposure' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
layout (binding = 1) uniform sampler2D shadowMap; // EXPECT: warning@:40 unused-uniform "uniform 'shadowMap' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform vec3 lightColor; // EXPECT: warning@:14 unused-uniform "uniform 'lightColor' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform float scale, bias; // EXPECT: warning@:22 unused-uniform "uniform 'bias' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
// Declared in both stages and read by neither: reported in each.
uniform float leftover; // EXPECT: warning@:15 unused-uniform "uniform 'leftover' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform mat4 lightSpaceMatrix; // EXPECT: warning@:14 unused-uniform "uniform 'lightSpaceMatrix' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform mat4 bones[4]; // EXPECT: warning@:14 unused-uniform "uniform 'bones' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
out vec3 vColor;
// The parameter of the same name hides the uniform: lightColor itself is never read.
vec3 shade(vec3 lightColor) { return lightColor * scale; }
// Nothing calls this: the shadow pass was dropped, so lightSpaceMatrix is unused too.
vec4 to_light_space(vec3 p) { return lightSpaceMatrix * vec4(p, 1.0); }
void main()
{
    {
        float exposure = 1.0;  // a local in a nested block, not the uniform
        vColor = shade(aPos) * exposure;
    }
    gl_Position = mvp * vec4(aPos, 1.0);
}
