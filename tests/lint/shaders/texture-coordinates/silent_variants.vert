#version 330 core
// Legitimate ways to pass the cube's texture coordinates on: each output comes from
// aTexCoords (or from nothing the cube feeds), so texture-coordinates stays quiet.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec2 aTexCoords;
out vec3 FragPos;
out vec3 Normal;
out vec2 Flipped;
out vec2 Transformed;
out vec2 FromFunction;
out vec2 FromLocal;
out vec2 Toggled;
out vec2 FromHelper;
out vec2 Scrolled;
out vec2 ScreenUV;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec2 uvScale;
uniform vec2 uvOffset;
uniform float scroll;
uniform bool planar;
vec2 mirrorU(vec2 uv) { return vec2(1.0 - uv.x, uv.y); }
void passCoordinates()
{
    FromHelper = aTexCoords; // a helper main() calls
}
void main()
{
    FragPos = vec3(model * vec4(aPos, 1.0));   // positions go to lighting, not to texture()
    Normal = mat3(transpose(inverse(model))) * aNormal;
    Flipped = vec2(aTexCoords.x, 1.0 - aTexCoords.y);   // an image stored top-down
    Transformed = aTexCoords * uvScale + uvOffset;      // a texture matrix by hand
    FromFunction = mirrorU(aTexCoords);
    vec2 uv = aTexCoords;                               // through a local
    uv.y = 1.0 - uv.y;
    FromLocal = uv;
    if (planar)                                         // planar mapping as an option,
        Toggled = aPos.xz + 0.5;                        // the chapter's coordinates otherwise
    else
        Toggled = aTexCoords;
    passCoordinates();
    Scrolled = aTexCoords;
    Scrolled.x += scroll;                               // scrolling: reads the output, not the cube
    gl_Position = projection * view * vec4(FragPos, 1.0);
    ScreenUV = gl_Position.xy / gl_Position.w * 0.5 + 0.5;  // screen space, from gl_Position
}
