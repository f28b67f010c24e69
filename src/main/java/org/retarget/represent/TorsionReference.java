package org.retarget.represent;

/**
 * The first point A of a torsion (A, B, C, D) = (a3, a2, a1, v). When a3, a2 and a1 are collinear
 * (the sine of the angle at a2 below {@link #COLLINEAR_SINE}; CMU's T-pose with straight elbows is
 * such a case) the torsion about a1 → a2 is undefined and ρ′ would not be bijective. Under
 * {@link AncestorRule#SKIP_ZERO_LENGTH} A is then the next ancestor further up the chain that is
 * not collinear with a2 and a1, and failing that B minus the world X axis (Y if bc is along X).
 * Extraction and reconstruction make the same choice, because reconstruction has the ancestors'
 * positions before it places v. {@link AncestorRule#LITERAL} takes a3 always.
 */
final class TorsionReference {
    /** Below this sine of the angle at B, A, B, C count as collinear. */
    static final double COLLINEAR_SINE = 1e-6;

    private TorsionReference() {
    }

    /**
     * Writes the point A for vertex v into {@code out[0..3)}, B into {@code out[3..6)} and C into
     * {@code out[6..9)}, read from positions {@code x}.
     */
    static void choose(AncestorChains chains, double[] x, int v, double[] out) {
        int a1 = chains.ancestor(v, 1);
        int a2 = chains.ancestor(v, 2);
        int a = chains.ancestor(v, 3);
        copy(x, a2, out, 3);
        copy(x, a1, out, 6);
        copy(x, a, out, 0);
        if (chains.rule() == AncestorRule.LITERAL || !collinear(out)) {
            return;
        }
        for (a = chains.above(a); a >= 0; a = chains.above(a)) {
            copy(x, a, out, 0);
            if (!collinear(out)) {
                return;
            }
        }
        for (int axis = 0; axis < 3; axis++) {
            copy(x, a2, out, 0);
            out[axis] -= 1;
            if (!collinear(out)) {
                return;
            }
        }
    }

    private static void copy(double[] x, int v, double[] out, int o) {
        out[o] = x[3 * v];
        out[o + 1] = x[3 * v + 1];
        out[o + 2] = x[3 * v + 2];
    }

    /** Whether points 0, 1, 2 of {@code p} are collinear (or two coincide). */
    static boolean collinear(double[] p) {
        double ux = p[0] - p[3];
        double uy = p[1] - p[4];
        double uz = p[2] - p[5];
        double wx = p[6] - p[3];
        double wy = p[7] - p[4];
        double wz = p[8] - p[5];
        double cx = uy * wz - uz * wy;
        double cy = uz * wx - ux * wz;
        double cz = ux * wy - uy * wx;
        double cross = Math.sqrt(cx * cx + cy * cy + cz * cz);
        double nu = Math.sqrt(ux * ux + uy * uy + uz * uz);
        double nw = Math.sqrt(wx * wx + wy * wy + wz * wz);
        return !(cross > COLLINEAR_SINE * nu * nw) || nu == 0 || nw == 0;
    }
}
