/**
 * The widgets' live captions (θ_x, ^0R_1, R = R_z(ψ) R_y(θ) R_x(φ), 30{,}5^\circ…) as MathML, which every browser
 * lays out itself: a lesson page then needs no TeX engine to draw its first widgets (KaTeX's JS is 77 KB gzipped;
 * issue 11). It reads the small part of TeX those captions use: letters, digits, operators, groups, sub- and
 * superscripts, primes, Greek letters, \mathbf, \mathrm, \text, \frac, \sqrt, a few accents, spaces and named
 * operators. Anything else throws an UnsupportedTex, and the caller hands that formula to KaTeX
 * (web/content/tex.js). Styles that make it look like KaTeX's output: tex.css.
 */

export class UnsupportedTex extends Error {}

const GREEK = {
  alpha: 'α',
  beta: 'β',
  gamma: 'γ',
  delta: 'δ',
  epsilon: 'ϵ',
  varepsilon: 'ε',
  zeta: 'ζ',
  eta: 'η',
  theta: 'θ',
  vartheta: 'ϑ',
  iota: 'ι',
  kappa: 'κ',
  lambda: 'λ',
  mu: 'μ',
  nu: 'ν',
  xi: 'ξ',
  pi: 'π',
  rho: 'ρ',
  sigma: 'σ',
  tau: 'τ',
  upsilon: 'υ',
  phi: 'ϕ',
  varphi: 'φ',
  chi: 'χ',
  psi: 'ψ',
  omega: 'ω',
  ell: 'ℓ',
  partial: '∂',
  infty: '∞',
  nabla: '∇',
};
// Capital Greek letters are upright in TeX, as KaTeX prints them.
const CAPITAL_GREEK = {
  Gamma: 'Γ',
  Delta: 'Δ',
  Theta: 'Θ',
  Lambda: 'Λ',
  Xi: 'Ξ',
  Pi: 'Π',
  Sigma: 'Σ',
  Upsilon: 'Υ',
  Phi: 'Φ',
  Psi: 'Ψ',
  Omega: 'Ω',
};
const OPERATORS = {
  times: '×',
  cdot: '⋅',
  pm: '±',
  mp: '∓',
  circ: '∘',
  to: '→',
  rightarrow: '→',
  leftarrow: '←',
  mapsto: '↦',
  leq: '≤',
  le: '≤',
  geq: '≥',
  ge: '≥',
  neq: '≠',
  ne: '≠',
  approx: '≈',
  equiv: '≡',
  sim: '∼',
  propto: '∝',
  in: '∈',
  perp: '⊥',
  parallel: '∥',
  cdots: '⋯',
  ldots: '…',
  dots: '…',
  langle: '⟨',
  rangle: '⟩',
  vert: '|',
  Vert: '‖',
  lVert: '‖',
  rVert: '‖',
  top: '⊤',
  intercal: '⊺',
  '{': '{',
  '}': '}',
  '|': '‖',
  '%': '%',
  '#': '#',
  '&': '&amp;',
};
const FUNCTIONS = new Set([
  'sin',
  'cos',
  'tan',
  'arcsin',
  'arccos',
  'arctan',
  'exp',
  'log',
  'ln',
  'det',
  'min',
  'max',
]);
// Widths of TeX's spaces, in em (\, \: \; \quad …), as KaTeX sets them.
const SPACES = { ',': 0.1667, ':': 0.2222, '>': 0.2222, ';': 0.2778, ' ': 0.3333, quad: 1, qquad: 2 };
const ACCENTS = { hat: '^', bar: '¯', vec: '→', dot: '˙', ddot: '¨', tilde: '~' };
const ASCII_OPERATORS = { '-': '−', '*': '∗', "'": '′' };

const escapeText = (s) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * @param {string} tex
 * @param {boolean} [display] a display formula (its own line) rather than inline
 * @returns {string} `<math class="tex">…</math>`, the source kept as its annotation
 * @throws {UnsupportedTex} when the formula uses TeX outside the subset above
 */
export function texToMathml(tex, display = false) {
  const parser = new Parser(String(tex));
  const body = parser.list(null);
  return (
    `<math class="tex"${display ? ' display="block"' : ''}><semantics><mrow>${body}</mrow>` +
    `<annotation encoding="application/x-tex">${escapeText(String(tex))}</annotation></semantics></math>`
  );
}

class Parser {
  constructor(src) {
    this.src = src;
    this.pos = 0;
    this.bold = false;
  }

  fail(why) {
    throw new UnsupportedTex(`${why} at ${this.pos} in "${this.src}"`);
  }

  skipSpaces() {
    while (this.pos < this.src.length && /\s/.test(this.src[this.pos])) this.pos++;
  }

  /** Atoms up to `close` (or the end), sub- and superscripts attached: MathML markup. */
  list(close) {
    const atoms = [];
    for (;;) {
      this.skipSpaces();
      if (this.pos >= this.src.length) {
        if (close) this.fail(`missing ${close}`);
        break;
      }
      const c = this.src[this.pos];
      if (c === close) {
        this.pos++;
        break;
      }
      if (c === '}') this.fail('unbalanced }');
      if (c === '_' || c === '^') {
        this.pos++;
        this.script(atoms, c);
        continue;
      }
      if (c === "'") {
        // x'' is x with a superscript ″: primes gather, as in TeX
        let primes = '';
        while (this.src[this.pos] === "'") {
          primes += '′';
          this.pos++;
        }
        this.script(atoms, '^', `<mo>${primes}</mo>`);
        continue;
      }
      const atom = this.atom();
      if (atom !== '') atoms.push(atom);
    }
    return atoms.map(render).join('');
  }

  /** Attaches a subscript or superscript (parsed, or given) to the last atom: {base, sub, sup}. */
  script(atoms, kind, given) {
    const last = atoms.length ? atoms[atoms.length - 1] : null;
    const target = last && last.base !== undefined ? last : { base: last ? asBase(last) : '<mrow></mrow>' };
    if (target !== last) {
      if (last) atoms[atoms.length - 1] = target;
      else atoms.push(target);
    }
    const key = kind === '_' ? 'sub' : 'sup';
    const value = given ?? this.argument();
    if (target[key] !== undefined) {
      if (key === 'sup' && given === undefined && /^<mo>′+<\/mo>$/.test(target.sup)) {
        target.sup = `<mrow>${target.sup}${value}</mrow>`; // x'^2
        return;
      }
      this.fail(`double ${kind}`);
    }
    target[key] = value;
  }

  /** One argument: a braced group or a single token. */
  argument() {
    this.skipSpaces();
    if (this.src[this.pos] === '{') {
      this.pos++;
      return wrap(this.list('}'));
    }
    if (this.pos >= this.src.length) this.fail('missing argument');
    return render(this.atom());
  }

  /** Scans one atom: a group, a number, a letter, a command or an operator, as MathML markup. */
  atom() {
    const src = this.src;
    const c = src[this.pos];
    if (c === '{') {
      this.pos++;
      // 30{,}5: TeX's way of writing a decimal comma without punctuation's space
      if (src.startsWith(',}', this.pos) && /\d/.test(src[this.pos + 2] ?? '')) {
        this.pos--;
        return this.number();
      }
      return wrap(this.list('}'));
    }
    if (/\d/.test(c) || (c === '.' && /\d/.test(src[this.pos + 1] ?? ''))) return this.number();
    if (/[A-Za-z]/.test(c)) {
      this.pos++;
      return this.bold ? `<mi mathvariant="normal" class="tex-bf">${c}</mi>` : `<mi>${c}</mi>`;
    }
    if (c === '\\') return this.command();
    if (c === '&' || c === '~' || c === '$' || c === '#' || c === '%') this.fail(`"${c}"`);
    this.pos++;
    if (/[\u0370-\u03ff]/.test(c)) return `<mi>${c}</mi>`;
    return `<mo>${escapeText(ASCII_OPERATORS[c] ?? c)}</mo>`;
  }

  number() {
    const src = this.src;
    let text = '';
    for (;;) {
      const c = src[this.pos];
      if (/\d/.test(c ?? '')) {
        text += c;
        this.pos++;
      } else if (c === '.' && /\d/.test(src[this.pos + 1] ?? '')) {
        text += '.';
        this.pos++;
      } else if (src.startsWith('{,}', this.pos) && /\d/.test(src[this.pos + 3] ?? '')) {
        text += ',';
        this.pos += 3;
      } else break;
    }
    return `<mn>${text}</mn>`;
  }

  command() {
    const src = this.src;
    this.pos++; // the backslash
    const match = /^[A-Za-z]+/.exec(src.slice(this.pos));
    const name = match ? match[0] : src[this.pos];
    if (name === undefined) this.fail('lone \\');
    this.pos += name.length;
    if (Object.hasOwn(SPACES, name)) return `<mspace width="${SPACES[name]}em"></mspace>`;
    if (name === '!') return '';
    if (Object.hasOwn(GREEK, name)) return `<mi>${GREEK[name]}</mi>`;
    if (Object.hasOwn(CAPITAL_GREEK, name)) return `<mi mathvariant="normal">${CAPITAL_GREEK[name]}</mi>`;
    if (Object.hasOwn(OPERATORS, name)) return `<mo>${OPERATORS[name]}</mo>`;
    if (FUNCTIONS.has(name)) {
      // sin θ takes a thin space, sin(θ) none, as in TeX
      const next = /^\s*(.)/.exec(src.slice(this.pos))?.[1];
      const space = next === '(' || next === '^' || next === '_' ? '' : '<mspace width="0.1667em"></mspace>';
      return `<mi mathvariant="normal">${name}</mi>${space}`;
    }
    switch (name) {
      case 'mathbf':
      case 'boldsymbol':
      case 'bm': {
        const outer = this.bold;
        this.bold = true;
        const arg = this.argument();
        this.bold = outer;
        return arg;
      }
      case 'mathrm':
      case 'operatorname':
        return `<mi mathvariant="normal">${escapeText(this.rawGroup())}</mi>`;
      case 'text':
      case 'textrm':
      case 'mbox':
        return `<mtext>${escapeText(this.rawGroup())}</mtext>`;
      case 'frac':
      case 'tfrac':
      case 'dfrac':
        return `<mfrac>${this.argument()}${this.argument()}</mfrac>`;
      case 'sqrt':
        if (src[this.pos] === '[') this.fail('\\sqrt[n]');
        return `<msqrt>${this.argument()}</msqrt>`;
      case 'left':
      case 'right':
      case 'big':
      case 'Big':
      case 'bigl':
      case 'bigr':
      case 'Bigl':
      case 'Bigr': {
        this.skipSpaces();
        if (src[this.pos] === '.') {
          this.pos++;
          return '';
        }
        return this.atom(); // the delimiter itself: MathML stretches fences
      }
      default:
        if (Object.hasOwn(ACCENTS, name))
          return `<mover accent="true">${this.argument()}<mo>${ACCENTS[name]}</mo></mover>`;
        return this.fail(`\\${name}`);
    }
  }

  /** A braced argument taken as plain text (\text{…}, \mathrm{…}). */
  rawGroup() {
    this.skipSpaces();
    if (this.src[this.pos] !== '{') this.fail('missing {');
    const end = this.src.indexOf('}', this.pos);
    if (end < 0) this.fail('missing }');
    const text = this.src.slice(this.pos + 1, end);
    if (/[\\{$]/.test(text)) this.fail('markup inside text');
    this.pos = end + 1;
    return text;
  }
}

const wrap = (markup) => `<mrow>${markup}</mrow>`;
// A script's base must be one element: a token or a group as it is, anything longer (\sin and its space) in a row.
const asBase = (markup) =>
  /^<(mi|mn|mo)[^>]*>[^<]*<\/\1>$/.test(markup) || /^<mrow>.*<\/mrow>$/.test(markup) ? markup : wrap(markup);

function render(atom) {
  if (typeof atom === 'string') return atom;
  const { base, sub, sup } = atom;
  if (sub !== undefined && sup !== undefined) return `<msubsup>${base}${sub}${sup}</msubsup>`;
  if (sub !== undefined) return `<msub>${base}${sub}</msub>`;
  return `<msup>${base}${sup}</msup>`;
}
