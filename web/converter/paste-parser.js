/**
 * What people paste into the converter, read into numbers: a bracketed or bare list (`[0.7071, 0, 0.7071, 0]`,
 * `0.7071 0 0.7071 0`), a numpy printout (`array([[ 1.0e+00, ...]])`), a constructor call whose argument order is
 * known (`glm::quat(w, x, y, z)`, `THREE.Quaternion(x, y, z, w)`, `Eigen::Quaterniond(w, x, y, z)`,
 * `tf2::Quaternion(x, y, z, w)`, `Rotation.from_quat([x, y, z, w])`), rows on lines or in nested brackets.
 *
 * Each number is read by the core's one number reader (`readNumber`, docs/conventions.md "Numbers typed by a
 * student"): this module only cuts the text into numbers. Separators: white space, `;`, and the comma. A comma is a
 * decimal comma only when the numbers are separated by white space, none has a decimal point and none more than one
 * comma (`0,5 0 0,5 0`);
 * everywhere else (`1,0,0,0`, `0.5, 0.5`) it separates numbers. docs/converter.md states the rules.
 */

/** At most this many characters are read (a 4×4 numpy printout in full precision is about 400). */
export const MAX_PASTE_LENGTH = 4000;

/**
 * Calls whose argument order is known, first match wins (Eigen before the plain `Quaternion(`). `order` is where the
 * scalar goes; `form` what the numbers are.
 */
const KNOWN_CALLS = [
  { source: 'eigen-quaternion', order: 'wxyz', pattern: /^(?:Eigen::)?Quaternion[df]\s*\(/ },
  { source: 'glm-quat', order: 'wxyz', pattern: /^(?:glm::)?(?:f|d)?quat\s*\(/ },
  { source: 'tf2-quaternion', order: 'xyzw', pattern: /^tf2::Quaternion\s*\(/ },
  { source: 'scipy-from-quat', order: 'xyzw', pattern: /^(?:\w+\.)*from_quat\s*\(/ },
  { source: 'three-quaternion', order: 'xyzw', pattern: /^(?:new\s+)?(?:THREE\.)?Quaternion\s*\(/ },
  { source: 'numpy-array', order: null, pattern: /^(?:np\.|numpy\.)?array\s*\(/ },
];

/** How the page names each recognised source (code, so the same in both languages). */
export const SOURCE_NAMES = Object.freeze({
  'eigen-quaternion': 'Eigen::Quaterniond(w, x, y, z)',
  'glm-quat': 'glm::quat(w, x, y, z)',
  'tf2-quaternion': 'tf2::Quaternion(x, y, z, w)',
  'scipy-from-quat': 'Rotation.from_quat([x, y, z, w])',
  'three-quaternion': 'THREE.Quaternion(x, y, z, w)',
  'numpy-array': 'numpy array',
  list: 'list',
});

/**
 * @typedef {{ ok: true, numbers: number[], rows: number[][] | null, source: string, order: 'wxyz'|'xyzw'|null }}
 *   Parsed rows: the numbers grouped as the text grouped them (lines or inner brackets), when it did
 * @typedef {{ ok: false, code: string, params: Record<string, string|number>, refusal?: object }} ParseError
 *   code: a key under `converter.paste.` in web/converter/strings.js
 */

/**
 * Cuts pasted text into numbers.
 * @param {unknown} input what the field holds
 * @param {(text: string) => { ok: boolean, value?: number, code?: string, fragment?: string }} readNumber the core's
 *   reader of one number (web/controls/number-reader: readTypedNumber)
 * @returns {Parsed | ParseError}
 */
export function parsePasted(input, readNumber) {
  const text = typeof input === 'string' ? input.trim() : '';
  if (text === '') return { ok: false, code: 'empty', params: {} };
  if (text.length > MAX_PASTE_LENGTH)
    return { ok: false, code: 'tooLong', params: { max: MAX_PASTE_LENGTH } };

  let body = text.replace(/;\s*$/, '');
  let source = 'list';
  let order = null;
  const call = KNOWN_CALLS.find((c) => c.pattern.test(body));
  if (call) {
    source = call.source;
    order = call.order;
    body = body.replace(call.pattern, '');
    if (!/\)\s*$/.test(body)) return { ok: false, code: 'unclosedCall', params: {} };
    body = body.replace(/\)\s*$/, '');
    // numpy's printout may end with a dtype: array([...], dtype=float32)
    body = body.replace(/,\s*dtype\s*=\s*[\w.]+\s*$/, '');
  }

  const rows = rowsOf(body);
  const flat = rows ? rows.join('\n') : body;
  const tokens = tokensOf(flat.replace(/[[\](){}]/g, ' '));
  if (tokens.length === 0) return { ok: false, code: 'noNumber', params: {} };
  const numbers = [];
  for (const [index, token] of tokens.entries()) {
    const reading = readNumber(token);
    if (!reading.ok) {
      return { ok: false, code: 'badNumber', params: { index: index + 1, text: token }, refusal: reading };
    }
    numbers.push(reading.value);
  }
  let grouped = null;
  if (rows) {
    grouped = rows.map((row) => tokensOf(row.replace(/[[\](){}]/g, ' ')).length);
    if (grouped.some((n) => n !== grouped[0]))
      return { ok: false, code: 'ragged', params: { counts: grouped.join(', ') } };
    let at = 0;
    grouped = grouped.map((n) => numbers.slice(at, (at += n)));
  }
  return { ok: true, numbers, rows: grouped, source, order };
}

/**
 * The rows of a matrix as the text groups them: the inner brackets of `[[a, b], [c, d]]`, else the non-empty lines
 * when there are several; null when the text is one group.
 * @param {string} body
 * @returns {string[] | null}
 */
function rowsOf(body) {
  const inner = body.match(/\[[^[\]]*\]/g);
  if (inner && inner.length > 1 && /\[\s*\[/.test(body)) return inner;
  const lines = body.split(/\r?\n/).filter((line) => /\S/.test(line.replace(/[[\](){},;]/g, '')));
  return lines.length > 1 ? lines : null;
}

/**
 * The number tokens of a text without brackets, by the separator rules above.
 * @param {string} text
 * @returns {string[]}
 */
function tokensOf(text) {
  const spaced = text
    .split(/[\s;]+/)
    .map((t) => t.replace(/^,+|,+$/g, ''))
    .filter((t) => t !== '');
  const decimalComma = spaced.length > 1 && !spaced.some((t) => t.includes('.') || t.split(',').length > 2);
  const pieces = decimalComma ? spaced : spaced.flatMap((t) => t.split(','));
  return pieces.map((t) => t.trim()).filter((t) => t !== '');
}
