package org.retarget.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.Skeleton;

/**
 * What a bone-length edit on one tree reaches: the joints whose rotation the solve may change
 * ({@link DgpSettings#editReach()}; not in the paper). The edit's uniform scale s is the
 * length-weighted median of the bones' length ratios ‖χ̂(v)‖ / ‖χ(v)‖ (1 when the edited bones make
 * less than half the length, e.g. one limb group or the trunk; 0.9 for {@code all=0.9} then
 * {@code shoulders=0.7}; 0.8 for {@code legs=0.8 arms=0.8}, which then frees the trunk); bone v (the OFFSET of v from parent(v)) is
 * <em>edited</em> when its target offset is not s times the source's. The angle transfer is exact up
 * to s wherever no edited bone lies between two vertices, so the joints the solve may turn are, for
 * every edited bone v, parent(v) and every joint below it; when parent(v) is the body's root, only v
 * and the joints below it (the root's orientation and the other limbs off it stay). The body's root
 * is the joint that carries the clip's translation ({@link RootTranslation#translatedJoint}): a root,
 * or a translated {@code Hips} below a still {@code joint_Root}, whose joints above only place the
 * clip and are never freed; its OFFSET and theirs are replaced by the translation, so an edit of
 * them frees nothing. Every other joint keeps
 * the transfer's rotation: its world direction, and that of every bone it carries, stays the
 * source's exactly. A uniform scale (or no edit) frees nothing: the output is the transfer.
 *
 * <p><b>World-held limbs.</b> An edit in the trunk frees the limbs hanging off it (a spine edit on
 * CMU frees LowerBack and below: the arms and the neck), though none of their bones changed; a held
 * <em>local</em> rotation cannot keep their world directions when the trunk above them turns. So
 * the top joint of each limb ({@link BodyMap}: an arm's clavicle, else its upper arm; the first neck
 * joint, else the head; a leg's thigh) that the edit frees while no bone strictly below it is edited
 * is <em>world-held</em> ({@link #worldHeldJoints}): it keeps the transfer's world rotation (on one
 * tree the source's), and every joint below it keeps the transfer's local rotation, so the whole
 * limb keeps the source's world directions and only translates with its top's position. A limb edit
 * (shoulders, arms, legs) edits a bone below its own top, or frees nothing above it: it world-holds
 * nothing, and its freed limb stays free. A top without three distinct rotation axes (whose every
 * local rotation has no Euler triple) is not world-held; neither is one below another.
 */
final class EditReach {
    /** Two offsets closer than this, relatively, are the same. */
    private static final double SAME = 1e-9;

    private EditReach() {
    }

    /**
     * Per joint of {@code s}, whether it is a proper ancestor of the body's root {@code bodyRoot}
     * (class comment): such joints only place the clip, have no vertex in the one-tree instance
     * ({@code DynDgp#of}) and keep the transfer's rotation in every mode; null where there is none.
     * {@link #heldJoints} holds them too.
     */
    static boolean[] aboveBody(Skeleton s, int bodyRoot) {
        if (s.parent(bodyRoot) < 0) {
            return null;
        }
        boolean[] above = new boolean[s.vertexCount()];
        for (int v = s.parent(bodyRoot); v >= 0; v = s.parent(v)) {
            above[v] = true;
        }
        return above;
    }

    /**
     * Whether each joint of {@code target} (the same tree as {@code source}, other offsets) keeps the
     * transfer's rotation under this edit.
     */
    static boolean[] heldJoints(Skeleton source, Skeleton target) {
        return heldJoints(source, target, 0);
    }

    /** {@link #heldJoints(Skeleton, Skeleton)} with the body's root {@code bodyRoot} (class comment). */
    static boolean[] heldJoints(Skeleton source, Skeleton target, int bodyRoot) {
        boolean[] held = locallyHeld(source, target, bodyRoot);
        boolean[] world = worldHeldJoints(source, target, bodyRoot);
        int n = target.vertexCount();
        boolean[] below = new boolean[n];
        for (int v = 0; v < n; v++) {
            int p = target.parent(v);
            below[v] = p >= 0 && (world[p] || below[p]);
            held[v] |= world[v] || below[v];
        }
        return held;
    }

    /**
     * The world-held joints of this edit (class comment): each keeps the transfer's world rotation;
     * they and every joint below them are among {@link #heldJoints}.
     */
    static boolean[] worldHeldJoints(Skeleton source, Skeleton target) {
        return worldHeldJoints(source, target, 0);
    }

    /** {@link #worldHeldJoints(Skeleton, Skeleton)} with the body's root {@code bodyRoot} (class comment). */
    static boolean[] worldHeldJoints(Skeleton source, Skeleton target, int bodyRoot) {
        int n = target.vertexCount();
        boolean[] held = locallyHeld(source, target, bodyRoot);
        double s = uniformScale(source, target);
        // whether some bone strictly below v is edited; children come after their parents
        boolean[] editedBelow = new boolean[n];
        for (int v = n - 1; v >= 0; v--) {
            int p = target.parent(v);
            if (p >= 0 && (editedBelow[v] || edited(source, target, v, s))) {
                editedBelow[p] = true;
            }
        }
        boolean[] world = new boolean[n];
        for (int top : limbTops(BodyMap.of(target))) {
            boolean nested = false;
            for (int a = target.parent(top); a >= 0; a = target.parent(a)) {
                nested |= world[a];
            }
            world[top] = !held[top] && !editedBelow[top] && !nested && target.parent(top) >= 0
                    && DeviationSmoothing.rotationColumns(target, top).length == 3
                    && DeviationSmoothing.order(target, top) != null;
        }
        return world;
    }

    /** The top joint of each limb: each arm's clavicle (else upper arm), the first neck joint (else the head), each thigh. */
    private static List<Integer> limbTops(BodyMap body) {
        List<Integer> tops = new ArrayList<>();
        for (BodyMap.Arm arm : body.arms()) {
            tops.add(arm.clavicle() >= 0 ? arm.clavicle() : arm.upperArm());
        }
        tops.add(body.neck().isEmpty() ? body.head() : body.neck().get(0));
        for (BodyMap.Leg leg : body.legs()) {
            tops.add(leg.thigh());
        }
        tops.removeIf(v -> v < 0);
        tops.sort(null);
        return tops;
    }

    /** Whether each joint keeps the transfer's local rotation by the edit's reach alone (no world-held limbs). */
    private static boolean[] locallyHeld(Skeleton source, Skeleton target, int bodyRoot) {
        int n = target.vertexCount();
        double s = uniformScale(source, target);
        boolean[] free = new boolean[n];
        for (int v = 0; v < n; v++) {
            int p = target.parent(v);
            // the body's root's OFFSET and those above it are replaced by the clip's translation
            boolean body = v != bodyRoot && !target.tree().isAncestor(v, bodyRoot);
            if (p >= 0 && body && edited(source, target, v, s)) {
                boolean aboveBody = p == bodyRoot || target.tree().isAncestor(p, bodyRoot);
                free[target.parent(p) < 0 || aboveBody ? v : p] = true;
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
