package org.retarget.represent;

/**
 * Bond (vector) angles, IUPAC torsion angles and their inverse, the NeRF placement of Parsons et al.
 * (J. Comput. Chem. 26, 2005), on points stored three per vertex in flat {@code double[]} arrays.
 * Angles in radians. These are the two angles of Section III of the paper (Definitions 1 and 2),
 * read as in ../shared/docs/METHOD.md §4:
 * <ul>
 * <li>the vector angle ζ_v at p(v) between x(pp) − x(p) and x(v) − x(p), in [0, π], computed as
 * atan2(‖u × w‖, u · w) (stable near 0 and π, unlike acos);</li>
 * <li>the signed torsion ω_v of the four points (ppp, pp, p, v) after IUPAC: with b1 = B − A,
 * b2 = C − B, b3 = D − C, n1 = b1 × b2, n2 = b2 × b3, ω = atan2(‖b2‖ (b1 · n2), n1 · n2), returned in
 * [0, 2π) (the paper's "smallest angle between planes" would lose the sign and with it
 * bijectivity).</li>
 * </ul>
 * Degenerate configurations (coincident or collinear points) give atan2(0, 0) = 0.
 */
public final class InternalCoordinates {
    private static final double TWO_PI = 2 * Math.PI;

    private InternalCoordinates() {
    }

    /** ζ: the angle at {@code b} between {@code a − b} and {@code c − b}, in [0, π]. */
    public static double vectorAngle(double[] x, int a, int b, int c) {
        double ux = x[3 * a] - x[3 * b];
        double uy = x[3 * a + 1] - x[3 * b + 1];
        double uz = x[3 * a + 2] - x[3 * b + 2];
        double wx = x[3 * c] - x[3 * b];
        double wy = x[3 * c + 1] - x[3 * b + 1];
        double wz = x[3 * c + 2] - x[3 * b + 2];
        double cx = uy * wz - uz * wy;
        double cy = uz * wx - ux * wz;
        double cz = ux * wy - uy * wx;
        return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ux * wx + uy * wy + uz * wz);
    }

    /** ω: the IUPAC dihedral of points {@code a, b, c, d} (vertices of {@code x}), in [0, 2π). */
    public static double torsion(double[] x, int a, int b, int c, int d) {
        double b1x = x[3 * b] - x[3 * a];
        double b1y = x[3 * b + 1] - x[3 * a + 1];
        double b1z = x[3 * b + 2] - x[3 * a + 2];
        double b2x = x[3 * c] - x[3 * b];
        double b2y = x[3 * c + 1] - x[3 * b + 1];
        double b2z = x[3 * c + 2] - x[3 * b + 2];
        double b3x = x[3 * d] - x[3 * c];
        double b3y = x[3 * d + 1] - x[3 * c + 1];
        double b3z = x[3 * d + 2] - x[3 * c + 2];
        double n1x = b1y * b2z - b1z * b2y;
        double n1y = b1z * b2x - b1x * b2z;
        double n1z = b1x * b2y - b1y * b2x;
        double n2x = b2y * b3z - b2z * b3y;
        double n2y = b2z * b3x - b2x * b3z;
        double n2z = b2x * b3y - b2y * b3x;
        double b2len = Math.sqrt(b2x * b2x + b2y * b2y + b2z * b2z);
        double w = Math.atan2(b2len * (b1x * n2x + b1y * n2y + b1z * n2z), n1x * n2x + n1y * n2y + n1z * n2z);
        return w < 0 ? w + TWO_PI : w;
    }

    /**
     * NeRF: writes into vertex {@code d} of {@code x} the point at distance {@code length} from
     * {@code c} with vector angle {@code zeta} at {@code c} (between {@code b − c} and {@code d − c})
     * and torsion {@code omega} of (a, b, c, d):
     * bc = (C − B)/‖C − B‖, n = (B − A) × bc normalised,
     * D = C + [bc | n × bc | n] · (−R cos ζ, R sin ζ cos ω, R sin ζ sin ω).
     *
     * <p>When A, B, C are collinear the torsion is undefined; an arbitrary normal to bc is used,
     * which is exact only when sin ζ = 0. A zero {@code length} puts D on C.
     *
     * @return false when the placement was degenerate (A, B, C collinear or B = C) and
     *         {@code length > 0}; the point is then written but may be wrong
     */
    public static boolean place(double[] x, int a, int b, int c, int d, double length, double zeta, double omega) {
        if (length == 0) {
            x[3 * d] = x[3 * c];
            x[3 * d + 1] = x[3 * c + 1];
            x[3 * d + 2] = x[3 * c + 2];
            return true;
        }
        double bcx = x[3 * c] - x[3 * b];
        double bcy = x[3 * c + 1] - x[3 * b + 1];
        double bcz = x[3 * c + 2] - x[3 * b + 2];
        double bcLen = Math.sqrt(bcx * bcx + bcy * bcy + bcz * bcz);
        boolean ok = bcLen > 0;
        if (!ok) {
            bcx = 1;
            bcy = 0;
            bcz = 0;
        } else {
            bcx /= bcLen;
            bcy /= bcLen;
            bcz /= bcLen;
        }
        double abx = x[3 * b] - x[3 * a];
        double aby = x[3 * b + 1] - x[3 * a + 1];
        double abz = x[3 * b + 2] - x[3 * a + 2];
        double nx = aby * bcz - abz * bcy;
        double ny = abz * bcx - abx * bcz;
        double nz = abx * bcy - aby * bcx;
        double nLen = Math.sqrt(nx * nx + ny * ny + nz * nz);
        double abLen = Math.sqrt(abx * abx + aby * aby + abz * abz);
        if (!(nLen > 1e-300) || nLen <= 1e-15 * abLen) {
            ok = false;
            // any unit normal to bc: cross with the axis least aligned with it
            double ex = 0;
            double ey = 0;
            double ez = 0;
            if (Math.abs(bcx) <= Math.abs(bcy) && Math.abs(bcx) <= Math.abs(bcz)) {
                ex = 1;
            } else if (Math.abs(bcy) <= Math.abs(bcz)) {
                ey = 1;
            } else {
                ez = 1;
            }
            nx = ey * bcz - ez * bcy;
            ny = ez * bcx - ex * bcz;
            nz = ex * bcy - ey * bcx;
            nLen = Math.sqrt(nx * nx + ny * ny + nz * nz);
        }
        nx /= nLen;
        ny /= nLen;
        nz /= nLen;
        // m = n × bc
        double mx = ny * bcz - nz * bcy;
        double my = nz * bcx - nx * bcz;
        double mz = nx * bcy - ny * bcx;
        double d1 = -length * Math.cos(zeta);
        double s = length * Math.sin(zeta);
        double d2 = s * Math.cos(omega);
        double d3 = s * Math.sin(omega);
        x[3 * d] = x[3 * c] + bcx * d1 + mx * d2 + nx * d3;
        x[3 * d + 1] = x[3 * c + 1] + bcy * d1 + my * d2 + ny * d3;
        x[3 * d + 2] = x[3 * c + 2] + bcz * d1 + mz * d2 + nz * d3;
        return ok;
    }
}
