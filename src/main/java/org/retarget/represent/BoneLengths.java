package org.retarget.represent;

import java.util.Optional;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The bone lengths ‖χ(v)‖ a motion actually uses: the length of each vertex's local translation
 * (its OFFSET, with position channels substituted where it has them, see
 * {@link org.retarget.skeleton.ForwardKinematics}). ρ′ assumes them constant (Section III); a motion
 * whose non-root position channels change a bone's length is not representable, and
 * {@link #problem()} says which bone and by how much.
 *
 * @param lengths  one per vertex, from frame 0 (OFFSET lengths for a motion without frames); owned
 *                 by the record
 * @param drifts   one per vertex: the largest change of its bone's length over the frames; owned by
 *                 the record
 * @param maxDrift the largest change of any non-root bone's length over the frames
 * @param problem  empty when every non-root bone keeps its length within 1e-9 × height
 */
public record BoneLengths(double[] lengths, double[] drifts, double maxDrift, Optional<String> problem) {

    /**
     * Empty when every vertex outside R keeps its bone length within 1e-9 × height, so that ρ′
     * rebuilds the positions (vertices in R are placed by their own channels, position channels
     * included); otherwise names the worst bone.
     */
    public Optional<String> problemOutside(AncestorChains chains) {
        Skeleton s = chains.skeleton();
        double tol = 1e-9 * Math.max(s.height(), Double.MIN_NORMAL);
        int worst = -1;
        for (int v = 0; v < drifts.length; v++) {
            if (!chains.inR(v) && drifts[v] > tol && (worst < 0 || drifts[v] > drifts[worst])) {
                worst = v;
            }
        }
        return worst < 0 ? Optional.empty() : Optional.of("bone " + s.name(worst) + " changes length by up to "
                + amount(drifts[worst], s) + " (position channels on a joint outside R)");
    }

    /** Measures the bone lengths of every frame of {@code motion}. */
    public static BoneLengths of(Motion motion) {
        Skeleton s = motion.skeleton();
        int n = s.vertexCount();
        double[] len = new double[n];
        for (int v = 0; v < n; v++) {
            len[v] = s.boneLength(v);
        }
        double tol = 1e-9 * Math.max(s.height(), Double.MIN_NORMAL);
        double maxDrift = 0;
        double[] drifts = new double[n];
        String worst = null;
        for (int v = 0; v < n; v++) {
            if (s.parent(v) < 0 || !hasPositionChannel(s, v) || motion.frameCount() == 0) {
                continue;
            }
            len[v] = translationLength(motion, s, v, 0);
            for (int t = 1; t < motion.frameCount(); t++) {
                double drift = Math.abs(translationLength(motion, s, v, t) - len[v]);
                drifts[v] = Math.max(drifts[v], drift);
                if (drift > maxDrift) {
                    maxDrift = drift;
                    if (drift > tol) {
                        worst = "bone " + s.name(v) + " changes length by up to " + amount(drift, s)
                                + " (position channels on a non-root joint)";
                    }
                }
            }
        }
        return new BoneLengths(len, drifts, maxDrift, Optional.ofNullable(worst));
    }

    /** {@code 6.3e-05 units (2.1e-06 x height)}: three significant digits, and relative to the height. */
    private static String amount(double drift, Skeleton s) {
        return String.format(java.util.Locale.ROOT, "%.3g units (%.2g x height)", drift,
                drift / Math.max(s.height(), Double.MIN_NORMAL));
    }

    private static boolean hasPositionChannel(Skeleton s, int v) {
        for (int k = 0; k < s.channelCount(v); k++) {
            if (!s.channel(v, k).isRotation()) {
                return true;
            }
        }
        return false;
    }

    private static double translationLength(Motion m, Skeleton s, int v, int frame) {
        double[] t = {s.offset(v, 0), s.offset(v, 1), s.offset(v, 2)};
        int start = s.channelStart(v);
        for (int k = 0; k < s.channelCount(v); k++) {
            Channel c = s.channel(v, k);
            if (!c.isRotation()) {
                t[c.axis()] = m.value(frame, start + k);
            }
        }
        return Math.sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    }
}
