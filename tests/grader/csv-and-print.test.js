// CSV cells a spreadsheet cannot run, whatever separator it splits on, and values printed so a file cannot rewrite
// the terminal (issue 21, §4).
import Papa from 'papaparse';
import { describe, expect, test } from 'vitest';
import { csvCell, toCsv } from '../../web/grader/csv.js';
import { printable } from '../../web/grader/printable.js';

/** Every piece a spreadsheet would see as a cell, splitting the CSV on `separator`. */
const pieces = (csv, separator) => Papa.parse(csv, { delimiter: separator }).data.flat();
const runnable = (cell) => /^\s*[=+\-@\uff1d\uff0b\uff0d\uff20\t\r]./su.test(cell);

describe('CSV cells', () => {
  const hostile = [
    '=HYPERLINK("http://evil","x")',
    '+1+1',
    '-2+3',
    '@SUM(A1)',
    '  =1+1',
    '\t=1',
    'Martin;=cmd|"/c calc"!A1',
    'Martin,=1+1',
    'a\n=1+1',
    '＝1+1',
  ];
  test.each(hostile)('%j cannot run, split on "," or ";"', (value) => {
    const csv = toCsv([[value, 'x']]);
    for (const separator of [',', ';'])
      for (const cell of pieces(csv, separator)) expect(runnable(cell), cell).toBe(false);
  });

  test('what is not a formula is written as it is; numbers as numbers', () => {
    expect(csvCell('Alice Martin')).toBe('Alice Martin');
    expect(csvCell('-')).toBe('-');
    expect(csvCell(-3)).toBe('-3');
    expect(csvCell(2.34567)).toBe('2.346');
    expect(csvCell('say "hi"')).toBe('"say ""hi"""');
    expect(csvCell(null)).toBe('');
    expect(toCsv([['a', 1]])).toBe('a,1\r\n');
  });
});

describe('printing what a file says', () => {
  test('control characters and bidirectional overrides are escaped, long values cut', () => {
    expect(printable('e\u001b[2J\u0007x')).toBe('e\\u001b[2J\\u0007x');
    expect(printable('abc\u202edef')).toBe('abc\\u202edef');
    expect(printable('\u009b31m')).toBe('\\u009b31m');
    expect(printable('Chloé Petit')).toBe('Chloé Petit');
    expect(printable('x'.repeat(300))).toHaveLength(201);
  });
});
