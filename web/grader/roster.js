/**
 * The class roster an instructor exports from the LMS: CSV with a header, comma or semicolon
 * separated (Papa Parse detects which), a UTF-8 BOM or not. Columns are recognised by name in
 * French or English; an ID number or an email is required.
 */
import Papa from 'papaparse';

const COLUMNS = {
  id: [
    'id',
    'id number',
    'idnumber',
    'student id',
    'student number',
    'numéro d’identification',
    "numéro d'identification",
    'matricule',
    'numéro étudiant',
    'numero etudiant',
  ],
  email: ['email', 'email address', 'e-mail', 'adresse de courriel', 'courriel', 'adresse email'],
  name: ['name', 'full name', 'nom complet', 'nom'],
  first: ['first name', 'firstname', 'prénom', 'prenom'],
  last: ['last name', 'lastname', 'surname', 'nom de famille'],
};

const normalise = (header) =>
  header
    .replace(/^\uFEFF/, '')
    .trim()
    .toLowerCase()
    .replace(/\s+/g, ' ');

/**
 * @param {string} text
 * @returns {{ ok: true, students: { id: string, email: string, name: string }[] } | { ok: false, reason: string }}
 */
export function parseRoster(text) {
  const parsed = Papa.parse(text.replace(/^\uFEFF/, ''), {
    header: true,
    skipEmptyLines: 'greedy',
    transformHeader: normalise,
  });
  const headers = parsed.meta.fields ?? [];
  const find = (names) => headers.find((h) => names.includes(h));
  const col = Object.fromEntries(Object.entries(COLUMNS).map(([k, names]) => [k, find(names)]));
  if (!col.id && !col.email)
    return {
      ok: false,
      reason: `no ID number or email column (columns found: ${headers.join(', ') || 'none'})`,
    };
  const students = [];
  for (const [i, row] of parsed.data.entries()) {
    const id = (col.id ? row[col.id] : '')?.trim() ?? '';
    const email = (col.email ? row[col.email] : '')?.trim() ?? '';
    if (!id && !email) return { ok: false, reason: `row ${i + 2} has neither an ID number nor an email` };
    const name = col.name
      ? (row[col.name] ?? '').trim()
      : [col.first && row[col.first], col.last && row[col.last]].filter(Boolean).join(' ').trim();
    students.push({ id, email, name });
  }
  if (students.length === 0) return { ok: false, reason: 'the roster lists no students' };
  return { ok: true, students };
}
