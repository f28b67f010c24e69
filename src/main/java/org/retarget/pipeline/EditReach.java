package org.retarget.pipeline;

import java.util.Arrays;
import org.retarget.skeleton.Skeleton;

/**
 * What a bone-length edit on one tree reaches: the joints whose rotation the solve may change
 * ({@link DgpSettings#editReach()}; not in the paper). The edit's uniform scale s is the
 * length-weighted median of the bones' length ratios ‖χ̂(v)‖ / ‖χ(v)‖ (1 when the edited bones make
 * less than half the length, e.g. one limb group or the trunk; 0.9 for {@code all=0.9} then
 * {@code shoulders=0.7}; 0.8 for {@code legs=0.8 arms=0.8}, which then frees the trunk); bone v (the OFFSET of v from parent(v)) is
 * <em>edited</em> when its target offset is not s times the source's. The angle transfer is exact up
 * to s wherever no edited bone lies between two vertices, so the joints the solve may turn are, for
 * every edited bone v, parent(v) and every joint below it; when parent(v) is a root, only v and the
 * joints below it (the root's orientation and the other limbs off it stay). Every other joint keeps
 * the transfer's rotation: its world direction, and that of every bone it carries, stays the
 * source's exactly. A uniform scale (or no edit) frees nothing: the output is the transfer.
 */
final class EditReach {
    /** Two offsets closer than this, relatively, are the same. */
    private static final double SAME = 1e-9;

    private EditReach() {
    }

    /**
     * Whether each joint of {@code target} (the same tree as {@code source}, other offsets) keeps the
     * transfer's rotation under this edit.
     */
    static boolean[] heldJoints(Skeleton source, Skeleton target) {
        int n = target.vertexCount();
        double s = uniformScale(source, target);
        boolean[] free = new boolean[n];
        for (int v = 0; v < n; v++) {
            int p = target.parent(v);
            if (p >= 0 && edited(source, target, v, s)) {
                free[target.parent(p) >= 0 ? p : v] = true;
            }
        }
        boolean[] held = new boolean[n];
        // parents come before their children in a BVH tree: a joint below a free one is free
        for (int v = 0; v < n; v++) {
            int p = target.parent(v);
            free[v] = free[v] || (p >= 0 && free[p]);
            held[v] = !free[v];
        }
        return held;
    }

    /** Whether bone {@code v}'s target offset differs from {@code s} times the source's. */
    static boolean edited(Skeleton source, Skeleton target, int v, double s) {
        double size = Math.max(target.boneLength(v), s * source.boneLength(v));
        double d2 = 0;
        for (int a = 0; a < 3; a++) {
            double d = target.offset(v, a) - s * source.offset(v, a);
            d2 += d * d;
        }
        return Math.sqrt(d2) > SAME * size;
    }

    /** The length-weighted median of the bones' length ratios (bones of length 0 in the source left out); 1 if none. */
    static double uniformScale(Skeleton source, Skeleton target) {
        int n = target.vertexCount();
        int count = 0;
        double total = 0;
        double[][] ratioLength = new double[n][];
        for (int v = 0; v < n; v++) {
            double length = source.boneLength(v);
            if (target.parent(v) >= 0 && length > 0) {
                ratioLength[count++] = new double[] {target.boneLength(v) / length, length};
                total += length;
            }
        }
        double[][] bones = Arrays.copyOf(ratioLength, count);
        Arrays.sort(bones, (a, b) -> Double.compare(a[0], b[0]));
        double seen = 0;
        for (double[] b : bones) {
            seen += b[1];
            if (seen >= total / 2) {
                return b[0];
            }
        }
        return 1;
    }
}
