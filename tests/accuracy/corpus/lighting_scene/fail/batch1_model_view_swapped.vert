#version 330 core
// cause: position
layout (location = 0) in vec3 aPos;

uniform mat4 projection;
uniform mat4 view;
uniform mat4 model;

void main()
{
	// clip = P * M * V * pos   (world first, then camera?)
	gl_Position = projection * model * view * vec4(aPos, 1.0);
}
