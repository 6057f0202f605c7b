uniform float exposure;
float gain()
{
    return exposure == 1.0 ? 1.0 : 0.5;
}
