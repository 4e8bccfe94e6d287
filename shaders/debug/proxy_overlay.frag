// Proxies show as a translucent blue overlay in the editor viewport.
layout(location = 0) out vec4 o_colour;
void main() { o_colour = vec4(0.2, 0.45, 1.0, 0.22); }
