package org.retarget.represent;

import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Skeleton;

/**
 * The inverse of ρ′: world positions from the Euler (and position) channels of the vertices in R
 * and (ζ, ω) of the others. Vertices in R are placed by forward kinematics (R is closed under
 * parents, so their channels suffice); then every other vertex, in vertex order (ancestors first),
 * by NeRF ({@link InternalCoordinates#place}) from its three ancestors (the first one chosen as in
 * {@link TorsionReference}) and its bone length.
 * Holds buffers: not thread-safe.
 */
public final class PositionRebuilder {
    private final AncestorChains chains;
    private final ForwardKinematics fk;
    private final double[] row;
    private final int n;
    private int lastDegenerate;
    /** A, B, C, D of the current placement. */
    private final double[] points = new double[12];

    public PositionRebuilder(AncestorChains chains) {
        this.chains = chains;
        Skeleton s = chains.skeleton();
        this.fk = new ForwardKinematics(s);
        this.row = new double[s.channelCount()];
        this.n = s.vertexCount();
    }

    /**
     * Rebuilds one frame into {@code out} (three per vertex).
     *
     * @param channels a frame row; only the channels of vertices in R are read
     * @param zeta     ζ per vertex from {@code offset}, radians (entries of R ignored)
     * @param omega    ω per vertex from {@code offset}, radians
     */
    public double[] rebuild(double[] channels, double[] zeta, double[] omega, int offset, double[] out) {
        Skeleton s = chains.skeleton();
        java.util.Arrays.fill(row, 0);
        for (int v = 0; v < n; v++) {
            if (chains.inR(v)) {
                int start = s.channelStart(v);
                System.arraycopy(channels, start, row, start, s.channelCount(v));
            }
        }
        double[] x = fk.compute(row).positions();
        int degenerate = 0;
        for (int v = 0; v < n; v++) {
            if (chains.inR(v)) {
                out[3 * v] = x[3 * v];
                out[3 * v + 1] = x[3 * v + 1];
                out[3 * v + 2] = x[3 * v + 2];
            } else {
                TorsionReference.choose(chains, out, v, points);
                if (!InternalCoordinates.place(points, 0, 1, 2, 3, chains.length(v), zeta[offset + v],
                        omega[offset + v])) {
                    degenerate++;
                }
                out[3 * v] = points[9];
                out[3 * v + 1] = points[10];
                out[3 * v + 2] = points[11];
            }
        }
        lastDegenerate = degenerate;
        return out;
    }

    /** How many placements of the last {@link #rebuild} had collinear ancestors (torsion undefined). */
    public int lastDegenerateCount() {
        return lastDegenerate;
    }
}
