/**
 * The options an emscripten module of the core is created with. In the browser none are needed: vite sees the glue's
 * `new URL("x.wasm", import.meta.url)`, serves the file in dev and emits it on build. In node the glue (built for the
 * web) cannot fetch a path, so the bytes are read here, unless the caller gives them.
 * @param {{ wasmBinary?: ArrayBuffer | Uint8Array }} options what the caller passed
 * @param {URL} wasmUrl where the .wasm is, next to its glue
 * @returns {Promise<{ wasmBinary?: ArrayBuffer | Uint8Array }>}
 */
export async function moduleOptions({ wasmBinary } = {}, wasmUrl) {
  if (wasmBinary) return { wasmBinary };
  if (typeof process === 'undefined' || !process.versions?.node || typeof window !== 'undefined') return {};
  // Hidden from the bundler: the browser build never reads files.
  const fsName = 'node:fs/promises';
  const { readFile } = await import(/* @vite-ignore */ fsName);
  return { wasmBinary: await readFile(wasmUrl) };
}
