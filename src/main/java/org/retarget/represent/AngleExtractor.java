package org.retarget.represent;

import org.retarget.skeleton.ForwardKinematics;

/**
 * Computes (ζ_v, ω_v) of every vertex not in R for one frame row: forward kinematics, then
 * {@link InternalCoordinates} on the chains. Angles in radians; ζ in [0, π], ω in [0, 2π).
 * Vertices in R get NaN. The torsion's first point follows {@link TorsionReference}. Holds buffers: not thread-safe.
 */
public final class AngleExtractor {
    private final AncestorChains chains;
    private final ForwardKinematics fk;
    private final int n;
    /** A, B, C, D of the current torsion. */
    private final double[] points = new double[12];

    public AngleExtractor(AncestorChains chains) {
        this.chains = chains;
        this.fk = new ForwardKinematics(chains.skeleton());
        this.n = chains.skeleton().vertexCount();
    }

    public AncestorChains chains() {
        return chains;
    }

    /**
     * Fills {@code zeta[offset + v]} and {@code omega[offset + v]} for every vertex v of the frame
     * {@code row} (channel values, radians).
     */
    public void extract(double[] row, double[] zeta, double[] omega, int offset) {
        double[] x = fk.compute(row).positions();
        fromPositions(x, zeta, omega, offset);
    }

    /** As {@link #extract} from world positions {@code x} (three per vertex). */
    public void fromPositions(double[] x, double[] zeta, double[] omega, int offset) {
        for (int v = 0; v < n; v++) {
            if (chains.inR(v)) {
                zeta[offset + v] = Double.NaN;
                omega[offset + v] = Double.NaN;
                continue;
            }
            TorsionReference.choose(chains, x, v, points);
            points[9] = x[3 * v];
            points[10] = x[3 * v + 1];
            points[11] = x[3 * v + 2];
            zeta[offset + v] = InternalCoordinates.vectorAngle(points, 1, 2, 3);
            omega[offset + v] = InternalCoordinates.torsion(points, 0, 1, 2, 3);
        }
    }

    /** World positions of the last {@link #extract}; owned by this object. */
    public double[] positions() {
        return fk.positions();
    }
}
