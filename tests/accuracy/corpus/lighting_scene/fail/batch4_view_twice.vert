#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 projection;
uniform mat4 view;
uniform mat4 model;

void main()
{
	mat4 mvp = projection * view * view;   // model -> world -> camera -> clip
	gl_Position = mvp * vec4(aPos, 1.0f);
}
