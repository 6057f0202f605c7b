   #   version   330   core   // spaces before and after '#' are allowed
out vec4 FragColor;
void main()
{
    FragColor = vec4(1.0);
}
