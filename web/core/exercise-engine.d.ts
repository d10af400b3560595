// Types of the exercise engine's facade (exercise-engine.js); the protocol is docs/exercises.md.

export type Lang = 'fr' | 'en';

/** A kind as the engine lists it: its name, the answer type of a sample variant, its parameters' defaults. */
export interface KindInfo {
  kind: string;
  answer: AnswerType;
  params: Record<string, unknown>;
}

/** What the student answers: { type, fields, … } (docs/exercises.md, "Answer types"). */
export interface AnswerType {
  type: string;
  fields?: number;
  unit?: string;
  options?: string[];
  items?: string[];
  [key: string]: unknown;
}

/** A submission: the raw text of each box, and the choice or the order if the type has one. */
export interface Submission {
  fields?: (string | number | null)[];
  choice?: string;
  order?: string[];
}

export interface Variant {
  /** name → { type, value, … }: what the statement shows. */
  values: Record<string, { type: string; value: unknown; [key: string]: unknown }>;
  answer: AnswerType;
  /** The right answer, in the form of a submission. */
  expected: Submission;
  /** The unit each box asks for, in the order of `fields` (the number reader accepts "90°" only in degrees). */
  units: NumberUnit[];
}

export type NumberUnit = 'plain' | 'degrees' | 'radians';

/** What the one number reader made of a box: its value, or a refusal with what it read (docs/exercises.md). */
export type BoxReading =
  { ok: true; value: number } | { ok: false; code: string; fragment: string; at: number };

export type GradeResult =
  | { status: 'invalid'; code: string; field: number; fragment?: string; at?: number }
  | { status: 'graded'; correct: boolean; score: number; misconception: string | null };

export interface ExerciseEngine {
  /** The version of the core C++ the engine is built from (the rotation core's `version`). */
  readonly version: string;
  kinds(): KindInfo[];
  /** 16 hex digits; attempt 0 is the graded variant, 1, 2, … practice. */
  deriveSeed(courseId: string, studentId: string, exerciseId: string, attempt?: number): string;
  generate(kind: string, params: Record<string, unknown> | undefined, seed: string): Variant;
  grade(
    kind: string,
    params: Record<string, unknown> | undefined,
    seed: string,
    submission: unknown,
    partialCredit?: Record<string, number>,
  ): GradeResult;
  /** The reading of one box as the student types, by the reader grade uses. */
  readBox(text: string, unit: NumberUnit): BoxReading;
}

export function loadExerciseEngine(options?: {
  wasmBinary?: ArrayBuffer | Uint8Array;
}): Promise<ExerciseEngine>;
