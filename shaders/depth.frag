#version 330 core
// Depth only: no colour is written (glColorMask off), so there is nothing to shade.
void main() {}
