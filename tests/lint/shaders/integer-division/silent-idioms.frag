#version 420 core
// Integer divisions that stay integers, or divisions that are not integer at all.
// Comments do not count: 1/2 of the screen, 7/2 texels.
out vec4 FragColor;
uniform int count;
uniform sampler2D tex;
uniform float width;

void main()
{
    // Integer declarations of every vector and precision form: truncation is what they ask for.
    ivec3 cells = ivec3(5/2);
    uvec2 halves = uvec2(5u/2u);
    const highp int kMid = 7/2;
    int first = 1, second = 7/2;  // the second declarator of an int statement
    // An integer quotient used as an integer: an index, texel coordinates, a texture size.
    float weights[4] = float[](0.1, 0.2, 0.3, 0.4);
    float picked = weights[count / 2];
    vec4 texel = texelFetch(tex, ivec2(gl_FragCoord.xy) / 2, 0);
    ivec2 halfSize = textureSize(tex, 0) / 2;
    // A built-in index divided into rows (gl_PrimitiveID, like gl_VertexID, is an index).
    float row = float(gl_PrimitiveID / 4);
    // Float divisions: a float left operand makes the integer literal a float.
    float product = 1.5 * 3/2;       // (1.5 * 3) / 2
    float chained = width / 2 / 2;   // (width / 2) / 2
    float lit = 1/2.0;               // one float literal makes it a float division
    float converted = float(count) / 2;
    vec2 centre = vec2(width) / 2.0;
    FragColor = vec4(float(cells.x + int(halves.x) + kMid + first + second + halfSize.x) + picked + texel.r + row +
                     product + chained + lit + converted + centre.x);
}
