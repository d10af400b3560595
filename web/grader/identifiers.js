/**
 * The identifiers a course may match its students on (course.json "studentIdentifier"): the one the site's identity
 * panel asks for, the roster column the grader looks it up in, and the column the LMS import maps on.
 */
export const IDENTIFIERS = /** @type {const} */ (['idnumber', 'email', 'username']);

/** The gradebook column Moodle's CSV import can map each one from ("Map from" → "Map to"). */
export const MOODLE_COLUMN = { idnumber: 'ID number', email: 'Email address', username: 'Username' };
