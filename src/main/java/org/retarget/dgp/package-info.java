/**
 * The dynamical distance geometry instance of Section IV: vertex pairs, target distances δ and
 * priorities π frame by frame, built from the source motion and the two morphologies, and the
 * priority-weighted stress over one frame's Euler angles with its analytic gradient.
 */
package org.retarget.dgp;
