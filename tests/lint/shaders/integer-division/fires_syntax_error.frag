#version 330 core
// A syntax error costs its statement: literal divisions elsewhere are still judged on what
// the parser read (the rules that need the whole tree do not run).
out vec4 FragColor;
void main()
{
    float half_ = 1/2; // EXPECT: warning@:20 integer-division "integer division 1/2 is 0, not 0.5; write 1.0/2.0"
    float broken = 1.0 +; // EXPECT: error compile, note@:25 syntax "the linter's GLSL parser could not read all of this shader (expected an expression, found ';'), so the rules that need its syntax tree did not run on it"
    FragColor = vec4(half_ * 7/2);
}
