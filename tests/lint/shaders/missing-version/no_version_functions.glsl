// Functions included by fires_include.frag (no #version: it is not a stage of its own).
vec3 brighten(vec3 c)
{
    return c * 1.5;
}
