// Overlay: the image's stored values, blended by its straight alpha.
in vec2 vUV;
layout(location = 0) out vec4 outColor;
uniform sampler2D overlayImage;
void main() { outColor = texture(overlayImage, vUV); }
