// THE list of exercise kinds: one line per folder of kinds/, ROT_KIND(Factory) naming the folder's
// make<Factory>() (kind.cpp) and spec<Factory>() (spec.cpp, the native tests' specification).
// The engine, listKinds() and the native test loop all enumerate this list, in this order (the
// order of core.exercises.kinds(), which the dumps compare byte for byte): add a kind by adding its
// folder and one line here.
//
// Deliberately no include guard: the includer defines ROT_KIND, includes this file, undefines it.
ROT_KIND(FrameMatrix)
ROT_KIND(ChangeOfFrame)
ROT_KIND(InverseRotation)
ROT_KIND(IdentifyElementary)
ROT_KIND(IsRotation)
ROT_KIND(CosineEntry)
ROT_KIND(EulerToMatrix)
ROT_KIND(MatrixToEuler)
ROT_KIND(GimbalLock)
ROT_KIND(WhichSequence)
ROT_KIND(IntrinsicToExtrinsic)
ROT_KIND(AxisAfterSequence)
ROT_KIND(EulerProductOrder)
ROT_KIND(AxisAngleFromMatrix)
ROT_KIND(QuatFromAxisAngle)
ROT_KIND(ComposeQuaternions)
