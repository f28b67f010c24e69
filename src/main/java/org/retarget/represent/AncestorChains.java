package org.retarget.represent;

import java.util.Arrays;
import org.retarget.skeleton.Skeleton;

/**
 * For each vertex v of a skeleton the ancestors a1, a2, a3 that its vector angle ζ_v (at a1,
 * between a2 and v) and torsion ω_v (of a3, a2, a1, v) use, and the set R of vertices with fewer
 * than three ancestors, which keep their Euler angles (Section III). Vertices are joints and End
 * Sites; the fictive root v0 is never an ancestor.
 *
 * <p>Under {@link AncestorRule#SKIP_ZERO_LENGTH}, a1 is the highest vertex that coincides with
 * p(v) (the top of a run of zero-length bones), a2 the highest coinciding with p(a1), and so on.
 * A vertex whose own bone has zero length is not in R if it has three such ancestors; its ζ and ω
 * are 0 by convention (atan2(0, 0)) and its position is its parent's (NeRF with length 0).
 * R is closed under taking parents under both rules.
 */
public final class AncestorChains {
    private final Skeleton skeleton;
    private final AncestorRule rule;
    private final double[] lengths;
    private final boolean[] zeroLength;
    /** Three per vertex: a1, a2, a3, each -1 when missing. */
    private final int[] ancestors;
    private final boolean[] inR;

    private AncestorChains(Skeleton skeleton, AncestorRule rule, double[] lengths, boolean[] zeroLength) {
        this.skeleton = skeleton;
        this.rule = rule;
        this.lengths = lengths;
        this.zeroLength = zeroLength;
        int n = skeleton.vertexCount();
        this.ancestors = new int[3 * n];
        this.inR = new boolean[n];
        Arrays.fill(ancestors, -1);
        for (int v = 0; v < n; v++) {
            int k = 0;
            for (int p = above(v); p >= 0 && k < 3; p = above(p)) {
                ancestors[3 * v + k++] = p;
            }
            inR[v] = k < 3;
        }
    }

    /**
     * Chains on the bone lengths of the skeleton's OFFSETs. A bone is of zero length when it is
     * shorter than 1e-9 × the skeleton height.
     */
    public static AncestorChains of(Skeleton skeleton, AncestorRule rule) {
        double[] len = new double[skeleton.vertexCount()];
        for (int v = 0; v < len.length; v++) {
            len[v] = skeleton.boneLength(v);
        }
        return of(skeleton, len, rule);
    }

    /** Chains on given bone lengths (one per vertex, copied), e.g. {@link BoneLengths#lengths()}. */
    public static AncestorChains of(Skeleton skeleton, double[] boneLengths, AncestorRule rule) {
        if (boneLengths.length != skeleton.vertexCount()) {
            throw new IllegalArgumentException("expected " + skeleton.vertexCount() + " bone lengths, was "
                    + boneLengths.length);
        }
        double tol = 1e-9 * Math.max(skeleton.height(), Double.MIN_NORMAL);
        boolean[] zero = new boolean[boneLengths.length];
        double[] len = boneLengths.clone();
        for (int v = 0; v < len.length; v++) {
            zero[v] = skeleton.parent(v) >= 0 && len[v] <= tol;
            if (zero[v]) {
                len[v] = 0;
            }
        }
        return new AncestorChains(skeleton, rule, len, zero);
    }

    public Skeleton skeleton() {
        return skeleton;
    }

    public AncestorRule rule() {
        return rule;
    }

    /** Whether v keeps its Euler angles (fewer than three ancestors). */
    public boolean inR(int v) {
        return inR[v];
    }

    /** Ancestor {@code k} (1, 2 or 3) of v, or -1 if v has fewer. */
    public int ancestor(int v, int k) {
        if (k < 1 || k > 3) {
            throw new IllegalArgumentException("ancestor index must be 1, 2 or 3, was " + k);
        }
        return ancestors[3 * v + k - 1];
    }

    /**
     * The ancestor that follows {@code u} on a chain under this rule (its parent, or under
     * SKIP_ZERO_LENGTH the top of the parent's run of zero-length bones), or -1 at the root.
     */
    public int above(int u) {
        int p = skeleton.parent(u);
        if (p < 0) {
            return -1;
        }
        if (rule == AncestorRule.SKIP_ZERO_LENGTH) {
            while (skeleton.parent(p) >= 0 && zeroLength[p]) {
                p = skeleton.parent(p);
            }
        }
        return p;
    }

    /** The length used for v's bone (0 for a zero-length bone). */
    public double length(int v) {
        return lengths[v];
    }

    /** Whether v's bone is of zero length, so that v coincides with its parent. */
    public boolean zeroLength(int v) {
        return zeroLength[v];
    }

    /** Number of vertices in R. */
    public int sizeOfR() {
        int c = 0;
        for (boolean b : inR) {
            if (b) {
                c++;
            }
        }
        return c;
    }

    /**
     * Whether the angles of v are structurally defined: v ∉ R and its four points are pairwise
     * distinct along the chain (always true under SKIP_ZERO_LENGTH for a vertex with a non-zero
     * bone; under LITERAL false when an ancestor coincides with the next).
     */
    public boolean anglesDefined(int v) {
        if (inR[v] || zeroLength[v]) {
            return false;
        }
        for (int k = 0; k < 2; k++) {
            int a = ancestors[3 * v + k];
            if (zeroLength[a]) {
                return false;
            }
        }
        return true;
    }
}
