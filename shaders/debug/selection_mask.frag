// Editor-only: marks the pixels the selected objects cover (the selection outline's mask).
layout(location = 0) out vec4 o_mask;
void main() { o_mask = vec4(1.0); }
