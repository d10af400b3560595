// Lesson 4's exercises in Chromium, as a student: one exercise of each kind answered with a classic mistake
// (built in node from the variant's statement, tests/site/rotation-space-mistakes.js) and then right, reading
// the feedback the page shows after each. The point of S³ is answered as −q, which is right too. Screenshots of
// every panel at desktop width, and of two at phone width, go to test-output/screenshots/.
import { describeExercisesAsStudent } from './exercises-as-student.js';
import { MISTAKES } from '../site/rotation-space-mistakes.js';

/** The mistake each exercise is answered with first: the first its variant allows, or the named one. */
const first = (kind, preferred) => (v) => {
  const all = MISTAKES[kind](v.values);
  const code = preferred in all ? preferred : Object.keys(all)[0];
  if (code) return [code, all[code]];
  // a variant no named mistake fits (a pair of uniform samplings…): another choice, wrong with no code
  return [null, { choice: v.answer.options.find((o) => o !== v.expected.choice) }];
};
const PLAN = {
  'rotation-vector': first('rotation-vector', 'half-angle'),
  'same-point': first('same-point'),
  'point-on-s3': first('point-on-s3', 'half-angle'),
  'double-cover-turn': first('double-cover-turn', 'double-cover'),
  'angle-at-point': first('angle-at-point', 'half-angle'),
  'rotation-distance': first('rotation-distance', 'euler-distance'),
  'uniform-sampling': first('uniform-sampling', 'uniform-parameters'),
};
const rightAnswer = (id, v) =>
  // −q is the same point of the rotation: accepted
  id === 'point-on-s3' ? { fields: v.expected.fields.map((c) => String(-Number(c))) } : v.expected;

describeExercisesAsStudent({
  title: 'lesson 4 exercises, as a student',
  lessonId: 'rotation-space',
  landing: 'rotation-ball',
  student: { id: '21907777', name: 'Sophus Lie' },
  plan: PLAN,
  rightAnswer,
  phoneShots: ['rotation-distance', 'uniform-sampling'],
});
