#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 objectColor;
uniform vec3 lightColor;

void main(){ FragColor = vec4(lightColor * (vec3(1.0) - objectColor), 1.0); } // the object absorbs objectColor and reflects the rest
