import { CanvasTexture, LinearFilter, Sprite, SpriteMaterial, SRGBColorSpace } from 'three';

/**
 * A text label that always faces the camera (axis letters, angle names).
 * @param {string} text e.g. 'x₁' or 'θ'
 * @param {string} color CSS colour
 * @param {number} [height] world units (the scene's unit is the length of a frame axis)
 * @returns {Sprite}
 */
export function makeTextSprite(text, color, height = 0.22) {
  const pixels = 96;
  const canvas = document.createElement('canvas');
  const context = canvas.getContext('2d');
  context.font = `bold ${pixels * 0.8}px system-ui, sans-serif`;
  const width = Math.ceil(context.measureText(text).width + pixels * 0.3);
  canvas.width = width;
  canvas.height = pixels;
  context.font = `bold ${pixels * 0.8}px system-ui, sans-serif`;
  context.textAlign = 'center';
  context.textBaseline = 'middle';
  // A pale halo keeps the letter readable over any background or axis.
  context.lineWidth = pixels * 0.12;
  context.strokeStyle = 'rgba(255,255,255,0.9)';
  context.strokeText(text, width / 2, pixels / 2);
  context.fillStyle = color;
  context.fillText(text, width / 2, pixels / 2);
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  texture.minFilter = LinearFilter;
  const sprite = new Sprite(new SpriteMaterial({ map: texture, depthTest: false, transparent: true }));
  sprite.scale.set((height * width) / pixels, height, 1);
  sprite.renderOrder = 10;
  return sprite;
}
