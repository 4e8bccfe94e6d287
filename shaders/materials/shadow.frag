// Shadow-map pass: depth only (the vertex stage is materials/material.vert with the light's matrix).
void main() {}
