import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

/**
 * three.js as the built site needs it: its WebGL renderer carries the GLSL of every material it has (ShaderChunk,
 * 148 KB, 26 KB gzipped), and the bundler cannot tell which ones a page may compile, because the renderer picks
 * them by the material's type at run time. The site draws with a handful of materials (MeshBasicMaterial,
 * MeshLambertMaterial, LineBasicMaterial, PointsMaterial, SpriteMaterial): this plugin keeps the chunks of those
 * materials' shaders, and the chunks they `#include`, and the renderer's own (tone mapping, colour space, the
 * background), and empties the others (issue 11, page weight: about 10 KB gzipped of every lesson page).
 *
 * The list of materials is read from the site's code, not written here: every `import { … } from 'three'` under
 * web/. A page that starts using another of three's materials (MeshPhongMaterial…) keeps its chunks with nothing to
 * change; one that uses a material this plugin does not know (a ShaderMaterial, a new three.js material) keeps every
 * chunk. An emptied chunk that were compiled anyway would not draw blank in silence: it holds a GLSL `#error` that
 * names it, which three.js prints with the shader's compile log.
 * @returns {import('vite').Plugin}
 */
export function threeShaderChunksPlugin() {
  const THREE = /[\\/]node_modules[\\/]three[\\/]build[\\/]three\.module\.js$/;
  const webRoot = fileURLToPath(new URL('../', import.meta.url));
  return {
    name: 'three-shader-chunks',
    apply: 'build',
    transform(code, id) {
      if (!THREE.test(id)) return null;
      const materials = materialsImported(webRoot);
      const trimmed = withUnusedChunksEmptied(code, materials);
      if (trimmed.error) {
        this.warn(`three.js shader chunks all kept: ${trimmed.error}`);
        return null;
      }
      return { code: trimmed.code, map: null };
    },
  };
}

/** The names ending in `Material` that the site's modules import from 'three'. @returns {Set<string>} */
export function materialsImported(root) {
  const names = new Set();
  const walk = (dir) => {
    for (const entry of readdirSync(dir, { withFileTypes: true })) {
      const path = join(dir, entry.name);
      if (entry.isDirectory()) {
        if (entry.name !== 'gen' && entry.name !== 'site-build') walk(path);
      } else if (entry.name.endsWith('.js')) {
        const source = readFileSync(path, 'utf8');
        for (const m of source.matchAll(/import\s*\{([^}]*)\}\s*from\s*['"]three['"]/g))
          for (const name of m[1].split(',').map((s) => s.trim().split(/\s+as\s+/)[0]))
            if (name.endsWith('Material')) names.add(name);
        // Shadows compile the renderer's own depth and distance materials.
        if (/\b(castShadow|shadowMap)\b/.test(source))
          names.add('MeshDepthMaterial').add('MeshDistanceMaterial');
      }
    }
  };
  walk(root);
  return names;
}

// Shaders the renderer compiles by itself, whatever the materials: the scene's background and cube maps.
const RENDERER_PROGRAMS = ['background', 'backgroundCube', 'cube'];
// Chunks the renderer prepends to every fragment shader (WebGLProgram).
const RENDERER_CHUNKS = ['tonemapping_pars_fragment', 'colorspace_pars_fragment', 'cube_vert'];

/**
 * @param {string} code three.module.js
 * @param {Set<string>} materials
 * @returns {{ code: string, kept: string[], emptied: string[] } | { error: string }}
 */
export function withUnusedChunksEmptied(code, materials) {
  const chunkBlock = blockAfter(code, 'const ShaderChunk = {');
  const idsBlock = blockAfter(code, 'const shaderIDs = {');
  const libBlock = blockAfter(code, 'const ShaderLib = {');
  if (!chunkBlock || !idsBlock || !libBlock) return { error: 'three.module.js is not laid out as expected' };

  /** chunk name → the variable holding its text */
  const variableOf = new Map([...chunkBlock.matchAll(/^\t(\w+): ([\w$]+),?$/gm)].map((m) => [m[1], m[2]]));
  const shaderIdOf = new Map([...idsBlock.matchAll(/^\t\t(\w+): '(\w+)',?$/gm)].map((m) => [m[1], m[2]]));
  /** program id (ShaderLib key) → its vertex and fragment chunks */
  const programs = new Map();
  const program =
    /(?:^\t|ShaderLib\.)(\w+):? =? ?\{[\s\S]*?vertexShader: ShaderChunk\.(\w+),\s*fragmentShader: ShaderChunk\.(\w+)/gm;
  for (const m of (libBlock + code.slice(code.indexOf('ShaderLib.physical = {'))).matchAll(program))
    if (!programs.has(m[1])) programs.set(m[1], [m[2], m[3]]);

  const roots = [...RENDERER_CHUNKS];
  for (const id of RENDERER_PROGRAMS) {
    if (!programs.has(id)) return { error: `no ShaderLib.${id}` };
    roots.push(...programs.get(id));
  }
  for (const material of materials) {
    const id = shaderIdOf.get(material);
    if (!id || !programs.has(id))
      return { error: `the site uses ${material}, whose shaders this plugin does not know` };
    roots.push(...programs.get(id));
  }

  const textOf = (name) => {
    const variable = variableOf.get(name);
    const m =
      variable &&
      code.match(new RegExp(`^(?:var|const) ${escape(variable)} = ("(?:[^"\\\\]|\\\\.)*");$`, 'm'));
    return m ? JSON.parse(m[1]) : undefined;
  };
  const kept = new Set();
  const missing = [];
  const keep = (name) => {
    if (kept.has(name)) return;
    const text = textOf(name);
    if (text === undefined) return missing.push(name);
    kept.add(name);
    for (const m of text.matchAll(/^[ \t]*#include +<([\w\d./]+)>/gm)) keep(m[1]);
  };
  roots.forEach(keep);
  if (missing.length) return { error: `chunks not found: ${missing.join(', ')}` };

  let out = code;
  const emptied = [];
  for (const [name, variable] of variableOf) {
    if (kept.has(name)) continue;
    const declaration = new RegExp(`^((?:var|const) ${escape(variable)} = )"(?:[^"\\\\]|\\\\.)*";$`, 'm');
    if (!declaration.test(out)) return { error: `the chunk ${name} is not one string` };
    const stub = `#error three.js shader chunk ${name} left out of the site's build (web/site-build/three-shader-chunks.js)`;
    out = out.replace(declaration, (_, head) => `${head}${JSON.stringify(stub)};`);
    emptied.push(name);
  }
  return { code: out, kept: [...kept], emptied };
}

const escape = (s) => s.replace(/[$]/g, '\\$');

/** The text of the object literal that opens with `opening`, up to the first `};` (these hold no statement). */
function blockAfter(code, opening) {
  const start = code.indexOf(opening);
  if (start < 0) return null;
  const end = code.indexOf('};', start);
  return end < 0 ? null : code.slice(start, end);
}
