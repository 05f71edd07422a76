// Overlay: a screen-space rectangle (renderer/overlay.cpp), drawn as a 4-vertex strip.
uniform vec4 rectNdc;  // left, bottom, right, top in normalised device coordinates
out vec2 vUV;
void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    // Row 0 of the image is its top: t = 0 at the top edge.
    vUV = vec2(corner.x, 1.0 - corner.y);
    gl_Position = vec4(mix(rectNdc.xy, rectNdc.zw, corner), 0.0, 1.0);
}
