// Lesson 5's exercises in Chromium, as a student: one exercise of each kind answered with a classic mistake
// (built in node from the variant's statement, tests/site/quaternions-mistakes.js) and then right, reading the
// feedback the page shows after each. The quaternion of an axis–angle is answered as −q, which is right too.
// Screenshots of every panel at desktop width, and of two at phone width, go to test-output/screenshots/.
import { describeExercisesAsStudent } from './exercises-as-student.js';
import { MISTAKES } from '../site/quaternions-mistakes.js';

/** The mistake each exercise is answered with first: the named one if the variant allows it, else the first. */
const first = (kind, preferred) => (v) => {
  const all = MISTAKES[kind](v.values);
  const code = preferred in all ? preferred : Object.keys(all)[0];
  return [code, all[code]];
};
const PLAN = {
  'quat-product': first('quat-product', 'reversed-order'),
  'quat-inverse': first('quat-inverse', 'conjugate-for-inverse'),
  'quaternions-quat-from-axis-angle': first('quat-from-axis-angle', 'half-angle'),
  'rotate-by-quaternion': first('rotate-by-quaternion', 'conjugate'),
  'quaternions-compose': first('compose-quaternions', 'reversed-order'),
  'matrix-from-quat': first('matrix-from-quat', 'unnormalized'),
  'quat-from-matrix': first('quat-from-matrix', 'slide-w-formula'),
  'axis-angle-from-quat': first('axis-angle-from-quat', 'slide-angle-formula'),
};
const rightAnswer = (id, v) =>
  // −q is the same rotation: accepted
  id === 'quaternions-quat-from-axis-angle'
    ? { fields: v.expected.fields.map((c) => String(-Number(c))) }
    : v.expected;

describeExercisesAsStudent({
  title: 'lesson 5 exercises, as a student',
  lessonId: 'quaternions',
  landing: 'non-commutative',
  student: { id: '21905555', name: 'William Rowan Hamilton' },
  plan: PLAN,
  rightAnswer,
  phoneShots: ['quat-from-matrix', 'matrix-from-quat'],
  typeset: true,
});
