import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { ShaderChunk, ShaderLib } from 'three';
import { coreTableWithoutDocsPlugin } from '../../web/site-build/core-table-docs.js';
import { fontFacesWoff2Only, woff2Sources } from '../../web/site-build/font-faces-woff2.js';
import { materialsImported, withUnusedChunksEmptied } from '../../web/site-build/three-shader-chunks.js';
import { BATCH_API, BATCH_SAMPLERS, CORE_FUNCTIONS } from '../../web/core/core-api-table.js';

// What the site's build leaves out of the pages (web/site-build/, issue 11): the core table's docs, the GLSL of
// three.js's materials the site never draws with, KaTeX's non-WOFF2 font sources. Each must leave what the pages
// use exactly as it was.

const root = new URL('../../', import.meta.url);
const read = (path) => readFileSync(new URL(path, root), 'utf8');

describe('the core table without its docs', () => {
  const plugin = coreTableWithoutDocsPlugin();
  const transform = (code, id) => {
    const errors = [];
    const out = plugin.transform.call({ error: (m) => errors.push(m) }, code, id);
    return { out, errors };
  };
  const id = fileURLToPath(new URL('web/core/core-api-table.js', root));

  it('keeps every function, argument and return type, and no doc', async () => {
    const { out, errors } = transform(read('web/core/core-api-table.js'), id);
    expect(errors).toEqual([]);
    expect(out.code).not.toMatch(/\bdoc\s*:\s*['"`]/);
    const url = `data:text/javascript;base64,${Buffer.from(out.code).toString('base64')}`;
    const cut = await import(/* @vite-ignore */ url);
    // eslint-disable-next-line no-unused-vars
    const withoutDoc = (list) => list.map(({ doc, ...rest }) => rest);
    expect(CORE_FUNCTIONS.filter((f) => typeof f.doc === 'string').length).toBeGreaterThan(80);
    expect(cut.CORE_FUNCTIONS).toEqual(withoutDoc(CORE_FUNCTIONS));
    expect(cut.BATCH_API).toEqual(withoutDoc(BATCH_API));
    expect(cut.BATCH_SAMPLERS).toEqual(withoutDoc(BATCH_SAMPLERS));
  });

  it('stops the build on a doc written another way, and leaves other files alone', () => {
    const odd = "export const T = [{ name: 'f',\n  doc:\n    'two lines' }];\n";
    expect(transform(odd, id).errors).toHaveLength(1);
    expect(transform(odd, '/x/web/core/rotation-core.js').out).toBeNull();
  });
});

describe('three.js without the shaders of unused materials', () => {
  const threeSource = read('node_modules/three/build/three.module.js');

  /** The ShaderChunk object of a (trimmed) three.module.js, evaluated from its declarations. */
  function chunksOf(code) {
    const start = code.search(/^var alphahash_fragment = /m);
    const end = code.indexOf('};', code.indexOf('const ShaderChunk = {')) + 2;
    expect(start).toBeGreaterThan(0);
    return new Function(`${code.slice(start, end)}\nreturn ShaderChunk;`)();
  }
  /** A shader with its includes resolved, as three.js's WebGLProgram does. */
  const resolve = (text, chunks) =>
    text.replace(/^[ \t]*#include +<([\w\d./]+)>/gm, (_, name) => {
      if (chunks[name] === undefined) throw new Error(`no chunk ${name}`);
      return resolve(chunks[name], chunks);
    });
  const PROGRAM = {
    MeshBasicMaterial: 'basic',
    LineBasicMaterial: 'basic',
    MeshLambertMaterial: 'lambert',
    PointsMaterial: 'points',
    LineDashedMaterial: 'dashed',
    SpriteMaterial: 'sprite',
    MeshPhongMaterial: 'phong',
  };

  it('reads the materials the site draws with from its imports', () => {
    const used = materialsImported(fileURLToPath(new URL('web/', root)));
    expect([...used]).toEqual(expect.arrayContaining(['MeshBasicMaterial', 'LineBasicMaterial']));
    for (const material of used) expect(PROGRAM, material).toHaveProperty(material);
  });

  it('leaves the shaders of the site’s materials and of the renderer exactly as three.js writes them', () => {
    const used = materialsImported(fileURLToPath(new URL('web/', root)));
    const trimmed = withUnusedChunksEmptied(threeSource, used);
    expect(trimmed.error).toBeUndefined();
    const chunks = chunksOf(trimmed.code);
    const programs = [...[...used].map((m) => PROGRAM[m]), 'background', 'backgroundCube', 'cube'];
    for (const id of programs)
      for (const stage of ['vertexShader', 'fragmentShader']) {
        const shader = resolve(ShaderLib[id][stage], chunks);
        expect(shader, `${id} ${stage}`).toBe(resolve(ShaderLib[id][stage], ShaderChunk));
        expect(shader).not.toContain('#error');
      }
    expect(chunks.colorspace_pars_fragment).toBe(ShaderChunk.colorspace_pars_fragment);
    expect(chunks.tonemapping_pars_fragment).toBe(ShaderChunk.tonemapping_pars_fragment);
    // and it does leave out what no such material reaches: the physically based lighting
    expect(chunks.lights_physical_pars_fragment).toMatch(
      /^#error three\.js shader chunk lights_physical_pars_fragment/,
    );
    expect(trimmed.code.length).toBeLessThan(threeSource.length - 40_000);
  });

  it('keeps a material’s chunks as soon as the site uses it', () => {
    const without = chunksOf(withUnusedChunksEmptied(threeSource, new Set(['MeshBasicMaterial'])).code);
    const withPhong = chunksOf(
      withUnusedChunksEmptied(threeSource, new Set(['MeshBasicMaterial', 'MeshPhongMaterial'])).code,
    );
    expect(without.lights_phong_pars_fragment).toContain('#error');
    expect(resolve(ShaderLib.phong.fragmentShader, withPhong)).toBe(
      resolve(ShaderLib.phong.fragmentShader, ShaderChunk),
    );
  });

  it('keeps every chunk when the site uses a material it does not know', () => {
    const result = withUnusedChunksEmptied(threeSource, new Set(['ShaderMaterial']));
    expect(result.error).toMatch(/ShaderMaterial/);
  });
});

describe('KaTeX’s fonts as WOFF2 only', () => {
  const katexCss = read('node_modules/katex/dist/katex.min.css');
  /** Runs the plugin's @font-face handler on the `src` of one rule, as PostCSS would. */
  const srcAfter = (src) => {
    const decl = { prop: 'src', value: src };
    fontFacesWoff2Only().AtRule['font-face']({ walkDecls: (name, visit) => name === 'src' && visit(decl) });
    return decl.value;
  };

  it('keeps each face’s one WOFF2 source and drops the WOFF and TrueType ones', () => {
    const sources = [...katexCss.matchAll(/@font-face\{[^}]*src:([^;}]*)/g)].map((m) => m[1]);
    expect(sources.length).toBeGreaterThan(15);
    for (const src of sources) {
      const woff2 = src.match(/url\([^)]*\.woff2\)\s*format\("woff2"\)/)[0];
      expect(srcAfter(src)).toBe(woff2);
    }
  });

  it('leaves a face without WOFF2 as it is, and splits no url at its commas', () => {
    expect(srcAfter('url(a.woff) format("woff")')).toBe('url(a.woff) format("woff")');
    expect(woff2Sources('url("a,b.woff2") format("woff2"), url(c.ttf) format("truetype")')).toEqual([
      'url("a,b.woff2") format("woff2")',
    ]);
  });
});
