// NOLINT(missing-version): kept as GLSL 1.10 on purpose for an old driver
varying vec3 vColor;
void main()
{
    gl_FragColor = vec4(vColor, 1.0);
}
