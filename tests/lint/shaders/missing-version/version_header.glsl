#version 330 core
// Included first by silent_include.frag: the version comes with the header.
