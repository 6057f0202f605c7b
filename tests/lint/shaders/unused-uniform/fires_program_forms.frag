#version 430 core
in vec3 vColor;
out vec4 FragColor;
uniform vec3 fogColor; // EXPECT: warning@:14 unused-uniform "uniform 'fogColor' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform float leftover; // EXPECT: warning@:15 unused-uniform "uniform 'leftover' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform vec3 color; // EXPECT: warning@:14 unused-uniform "uniform 'color' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform vec3 rimColor; // EXPECT: warning@:14 unused-uniform "uniform 'rimColor' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
struct Material { vec3 color; float shininess; };
uniform Material material;
uniform Material backMaterial; // EXPECT: warning@:18 unused-uniform "uniform 'backMaterial' is declared but never used by any stage of the program: GL drops it and setting it does nothing"
uniform vec3 tintColor;
// USE_FOG is commented out: the fog term is compiled out, and fogColor with it.
//#define USE_FOG
#define USE_TINT
// Only the vec3 overload reads rimColor, and only the float one is called.
vec3 rim(float k) { return vec3(k); }
vec3 rim(vec3 n) { return n * rimColor; }
void main()
{
    vec3 c = vColor * material.color + rim(material.shininess);  // the member 'color' is not the uniform 'color'
#ifdef USE_FOG
    c = mix(c, fogColor, 0.5);
#endif
#ifdef USE_TINT
    c *= tintColor;
#endif
    FragColor = vec4(c, 1.0);
}
