#version 330 core
// cause: object-colour
out vec4 FragColor;

uniform vec3 lightColor;
uniform vec3 objectColor;

// how much light the object reflects, as a single number
float reflectance(vec3 c)
{
    return dot(c, vec3(0.299, 0.587, 0.114));
}

void main()
{
    vec3 result = lightColor * reflectance(objectColor);
    FragColor = vec4(result, 1.0);
}
