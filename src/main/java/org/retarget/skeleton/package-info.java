/**
 * The immutable character model: a skeleton tree of joints and End Sites with offsets and channel
 * layout, a motion as rows of channel values, and forward kinematics from channel values to world
 * positions.
 *
 * <p>Conventions, fixed here once: angles are radians; Euler channels are intrinsic and applied in
 * each joint's own listed order, {@code R = R_c1(a1) R_c2(a2) R_c3(a3)}; position channels of any
 * joint <em>replace</em> the matching component of its OFFSET (Blender, bvhio, Holden's BVH.py),
 * so a joint's local translation is its OFFSET with every listed position channel substituted.
 * Where a file's channels below the root are amounts added to the OFFSET
 * ({@code org.retarget.bvh.PositionReading}), the BVH reader adds the OFFSET to them, so that the
 * model's values are the translation on every joint ({@link Skeleton#positionsAddedToOffset}).
 */
package org.retarget.skeleton;
