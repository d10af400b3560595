/**
 * The class roster an instructor exports from the LMS: CSV with a header, comma or semicolon separated (Papa Parse
 * detects which), a UTF-8 BOM or not. Two kinds are read alike:
 * - Moodle's participants export (or any list): columns recognised by name in French or English;
 * - Moodle's assignment "grading worksheet" (Download grading worksheet): its `Identifier` column holds
 *   `Participant NNN`, the number Moodle also puts in each upload's folder name (`Name_NNN_assignsubmission_file_`),
 *   so the uploader of every file can be told; the worksheet itself is kept, to be filled in (worksheet.js).
 * The course says which identifier the students typed on the site (course.json "studentIdentifier": ID number,
 * email or username); the roster must have that column. A row without it is kept (it cannot be imported, and
 * unmatched.csv says so); the same identifier on two rows is refused, since no grade could be given to either safely.
 */
import Papa from 'papaparse';
import { reason } from './messages.js';

const COLUMNS = {
  idnumber: [
    'id number',
    'idnumber',
    'student id',
    'student number',
    'numéro d’identification',
    "numéro d'identification",
    'matricule',
    'numéro étudiant',
    'numéro d’étudiant',
    "numéro d'étudiant",
    'numero etudiant',
    'sis user id',
    'id',
  ],
  email: [
    'email',
    'email address',
    'e-mail',
    'adresse de courriel',
    'courriel',
    'adresse email',
    'adresse e-mail',
  ],
  username: ['username', 'user name', 'nom d’utilisateur', "nom d'utilisateur", 'sis login id', 'login'],
  participant: ['identifier', 'identifiant'],
  name: ['name', 'full name', 'nom complet', 'student', 'étudiant'],
  first: ['first name', 'firstname', 'prénom', 'prenom'],
  last: ['last name', 'lastname', 'surname', 'nom de famille', 'nom'],
};

const normalise = (header) =>
  header
    .replace(/^\uFEFF/, '')
    .trim()
    .toLowerCase()
    .replace(/\s+/g, ' ');

/** `Participant 123456` (Moodle's English and French words alike) → "123456" */
export const participantNumber = (text) => /^\s*\D*?(\d+)\s*$/.exec(String(text ?? ''))?.[1] ?? '';

/** A key to compare identifiers by: trimmed, case folded (emails and usernames are case-insensitive in Moodle). */
export const identifierKey = (value) =>
  String(value ?? '')
    .trim()
    .toLowerCase();

/**
 * @param {string} text
 * @param {{ identifier?: 'idnumber' | 'email' | 'username' }} [options] the course's identifier (default idnumber)
 * @returns {{ ok: true, students: { idnumber: string, email: string, username: string, participant: string,
 *   name: string, row: number }[], worksheet: { fields: string[], rows: Record<string, string>[] } | null } |
 *   { ok: false, reason: { code: string, params: object } }}
 */
export function parseRoster(text, { identifier = 'idnumber' } = {}) {
  const parsed = Papa.parse(text.replace(/^\uFEFF/, ''), {
    header: true,
    skipEmptyLines: 'greedy',
    transformHeader: normalise,
  });
  const headers = parsed.meta.fields ?? [];
  const used = new Set();
  const find = (names) => {
    const found = names.map((n) => headers.find((h) => h === n && !used.has(h))).find(Boolean);
    if (found) used.add(found);
    return found;
  };
  // Most specific first: the worksheet's Identifier before a bare "id", "full name" before "nom".
  const col = {};
  for (const key of ['participant', 'email', 'username', 'idnumber', 'name', 'first', 'last'])
    col[key] = find(COLUMNS[key]);
  // "Identifier" is the worksheet's only when it holds Participant numbers.
  if (col.participant && !parsed.data.some((row) => /\d/.test(row[col.participant] ?? '')))
    col.participant = undefined;
  if (!col[identifier])
    return {
      ok: false,
      reason: reason('roster.no-column', {
        identifier: reason(`identifier.${identifier}`),
        columns: headers.join(', ') || '—',
      }),
    };
  const students = [];
  const firstRow = new Map();
  for (const [i, row] of parsed.data.entries()) {
    const cell = (key) => (col[key] ? (row[col[key]] ?? '').trim() : '');
    const student = {
      idnumber: cell('idnumber'),
      email: cell('email'),
      username: cell('username'),
      participant: participantNumber(cell('participant')),
      name: cell('name') || [cell('first'), cell('last')].filter(Boolean).join(' '),
      row: i + 2,
    };
    const key = identifierKey(student[identifier]);
    if (key) {
      if (firstRow.has(key))
        return {
          ok: false,
          reason: reason('roster.duplicate', {
            row: i + 2,
            value: student[identifier],
            first: firstRow.get(key),
          }),
        };
      firstRow.set(key, i + 2);
    }
    students.push(student);
  }
  if (students.length === 0) return { ok: false, reason: reason('roster.empty') };
  const isWorksheet = Boolean(col.participant) && students.some((s) => s.participant);
  return {
    ok: true,
    students,
    // the worksheet as downloaded (original header names), to be written back filled in
    worksheet: isWorksheet ? worksheetOf(text) : null,
  };
}

function worksheetOf(text) {
  const raw = Papa.parse(text.replace(/^\uFEFF/, ''), { header: true, skipEmptyLines: 'greedy' });
  return { fields: raw.meta.fields ?? [], rows: raw.data };
}
