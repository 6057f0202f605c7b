#version 330 core
// A vertex shader linted alone (no same-stem fragment shader): a note, the other stage may read it.
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normalMatrix; // EXPECT: note@:14 unused-uniform "uniform 'normalMatrix' is not used in this stage (lint it with the program's other stages to know whether GL drops it)"
uniform vec3 lightPos; // EXPECT: note@:14 unused-uniform "uniform 'lightPos' is not used in this stage (lint it with the program's other stages to know whether GL drops it)"
uniform float pointSize; // EXPECT: note@:15 unused-uniform "uniform 'pointSize' is not used in this stage (lint it with the program's other stages to know whether GL drops it)"
out vec3 Normal;
void main()
{
    Normal = aNormal;  // normalMatrix was meant here
#if 0
    gl_PointSize = pointSize;
#endif
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
