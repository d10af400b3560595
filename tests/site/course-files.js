import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

/** Reads the course's data files from lessons/ for the site tests. */

export const lessonsDir = fileURLToPath(new URL('../../lessons/', import.meta.url));
const readJson = (path) => JSON.parse(readFileSync(path, 'utf8'));

export const manifest = readJson(`${lessonsDir}manifest.json`);
export const lessonSchema = readJson(`${lessonsDir}lesson.schema.json`);
export const manifestSchema = readJson(fileURLToPath(new URL('./manifest.schema.json', import.meta.url)));

/** @returns {string[]} every lesson folder (a folder of lessons/ that holds anything) */
export function lessonFolders() {
  return readdirSync(lessonsDir, { withFileTypes: true })
    .filter((entry) => entry.isDirectory())
    .map((entry) => entry.name)
    .sort();
}

/** @param {string} id @param {string} file @returns {boolean} */
export const lessonFileExists = (id, file) => existsSync(`${lessonsDir}${id}/${file}`);
/** @param {string} id @param {string} file @returns {string} */
export const readLessonFile = (id, file) => readFileSync(`${lessonsDir}${id}/${file}`, 'utf8');
/** @param {string} id @returns {object} */
export const readLesson = (id) => JSON.parse(readLessonFile(id, 'lesson.json'));

/** @returns {string[]} the ids of the lessons the manifest marks ready */
export const readyIds = () => manifest.lessons.filter((l) => l.status === 'ready').map((l) => l.id);
