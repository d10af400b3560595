// Lesson 7's exercises in Chromium, as a student: one exercise of each kind answered with a classic mistake (built
// in node from the variant's statement, tests/site/dual-quaternions-mistakes.js) and then right, reading the
// feedback the page shows after each. Screenshots of every panel at desktop width, and of two at phone width, go to
// test-output/screenshots/.
import { describeExercisesAsStudent } from './exercises-as-student.js';
import { MISTAKES } from '../site/dual-quaternions-mistakes.js';

/** The mistake each exercise is answered with first: the named one if its variant allows it, else the first. */
const first = (kind, preferred) => (v) => {
  const all = MISTAKES[kind](v.values);
  const code = preferred in all ? preferred : Object.keys(all)[0];
  return [code, all[code]];
};
const PLAN = {
  'compose-rigid-motions': first('compose-rigid-motions', 'reversed-order'),
  'dual-quat-from-motion': first('dual-quat-from-motion', 'half-factor-dropped'),
  'dual-quat-translation': first('dual-quat-translation', 'reversed-order'),
  'dual-quat-transform-point': first('dual-quat-transform-point', 'conjugate'),
  'screw-slide': first('screw-slide', 'slide-is-length'),
  'lbs-vertex': first('lbs-vertex', 'weights-swapped'),
  'dlb-vertex': first('dlb-vertex', 'blend-sign-not-aligned'),
};

describeExercisesAsStudent({
  title: 'lesson 7 exercises, as a student',
  lessonId: 'dual-quaternions',
  landing: 'rigid-motions',
  student: { id: '21907777', name: 'William Clifford' },
  plan: PLAN,
  phoneShots: ['dlb-vertex', 'compose-rigid-motions'],
  typeset: true,
});
