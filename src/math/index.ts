export { MathError, isMathError, type MathErrorCode } from './errors';
export { clamp, tanMinusX } from './epsilon';
export * from './thresholds';
export { deltaCurve, hermiteAt, errorCurve, staircase, measureOf, FAMILY_DEG, type Measure, type XY, type Knot } from './curves';
export { dot, norm, normalize, lerp, angleBetween, unitAngle, mid, type Vec, type MutVec } from './vec';
export {
  slerp, slerpInto, nlerp, nlerpInto, correctedNlerp, correctedNlerpInto, slerpTextbookInto, slerpInterpolator, type SlerpInterpolator,
} from './interpolate';
export { delta, deltaUnchecked, deltaSlopeUnchecked, maxError, maxErrorAt, maxAngleForError, angularError, maxGapAt, SMALL_ANGLE_T_STAR } from './lag';
export {
  planSubdivision, subdivide, piecewiseNlerp, piecewiseNlerpInto, errorMeasures,
  type SubdivisionMethod, type SubdivisionPlan, type ErrorMeasures,
} from './subdivide';
export { quatFromAxisAngle, shortestPath, quatArcAngle, rotationAngle, quatSlerp, quatToAxisAngle, type Quat } from './quat';
export {
  circleConstruction, construction, closestOnSphere, projectToCircle, projectToSphere,
  type CircleConstruction, type Construction, type ConstructionStatus, type Point2,
} from './construction';
export { nlerpFlat, slerpTextbookFlat, packNodes, piecewiseNlerpFlat, piecewiseNlerpFlatAt, onlerpFlat } from './flat4';
export { turnInPlane, quatMultiply, quatConjugate, relativeTurn, withTurn } from './turn';
export { localConstruction, type LocalConstruction, type Local } from './lens';
