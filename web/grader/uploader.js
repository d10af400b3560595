/**
 * Who uploaded a file, as the LMS says it, so a file cannot hand in for someone else. Moodle's "Download all
 * submissions" names each upload after its uploader, whatever the file says inside:
 *   `<Full name>_<participant number>_assignsubmission_file_/<file>`   (folders, the default), or
 *   `<Full name>_<participant number>_assignsubmission_file_<file>`    (without folders),
 * where the participant number is the one of the grading worksheet's `Identifier` (`Participant NNN`) and the full
 * name has its underscores turned into spaces (mod/assign/locallib.php, download_submissions). The uploader is then
 * found on the roster: by participant number when the roster is the grading worksheet, else by full name when
 * exactly one roster row has it.
 */
import { identifierKey } from './roster.js';

const MOODLE_SEGMENT = /^(.+)_(\d+)_assignsubmission_[a-z]+_/;

/**
 * @param {string} path the file's name as collected (folders, zip entries after `!`)
 * @returns {{ folder: string, name: string, participant: string } | null}
 */
export function uploaderOf(path) {
  const segments = String(path).split(/[\\/!]/);
  for (let i = segments.length - 1; i >= 0; i--) {
    const m = MOODLE_SEGMENT.exec(segments[i]);
    if (m) return { folder: m[0], name: m[1].trim(), participant: m[2] };
  }
  return null;
}

const nameKey = (name) =>
  String(name ?? '')
    .normalize('NFC')
    .trim()
    .toLowerCase()
    .replace(/\s+/g, ' ');

/**
 * Finds uploaders on the roster.
 * @param {{ participant: string, name: string }[]} roster
 */
export function uploaderIndex(roster) {
  const byParticipant = new Map();
  const byName = new Map();
  for (const s of roster) {
    if (s.participant) byParticipant.set(s.participant, s);
    const k = nameKey(s.name);
    if (k) byName.set(k, byName.has(k) ? null : s); // null: two students of that name, not usable
  }
  return {
    /** @returns {object|null} the roster row of the uploader, null when it cannot be told */
    find(uploader) {
      if (!uploader) return null;
      if (byParticipant.size > 0) return byParticipant.get(uploader.participant) ?? null;
      return byName.get(nameKey(uploader.name)) ?? null;
    },
  };
}

/** Whether two roster rows are the same student. */
export const sameStudent = (a, b, identifier) =>
  a === b ||
  (identifierKey(a?.[identifier]) !== '' &&
    identifierKey(a?.[identifier]) === identifierKey(b?.[identifier]));
