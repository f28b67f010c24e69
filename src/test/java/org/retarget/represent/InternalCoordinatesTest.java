package org.retarget.represent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.jqwik.api.Assume;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;

class InternalCoordinatesTest {

    @Test
    void iupacDihedralOfTheReferenceQuadrupleIsPlus90Degrees() {
        double[] x = {1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 1};
        assertEquals(90.0, Math.toDegrees(InternalCoordinates.torsion(x, 0, 1, 2, 3)), 1e-12);
        // mirrored D gives the other sign, stored in [0, 2π): 270°
        double[] m = {1, 0, 0, 0, 0, 0, 0, 0, 1, 0, -1, 1};
        assertEquals(270.0, Math.toDegrees(InternalCoordinates.torsion(m, 0, 1, 2, 3)), 1e-12);
    }

    @Test
    void vectorAngleIsTheBondAngleAtTheMiddlePoint() {
        double[] x = {1, 0, 0, 0, 0, 0, 0, 2, 0, -3, 0, 0};
        assertEquals(90.0, Math.toDegrees(InternalCoordinates.vectorAngle(x, 0, 1, 2)), 1e-12);
        assertEquals(180.0, Math.toDegrees(InternalCoordinates.vectorAngle(x, 0, 1, 3)), 1e-12);
        assertEquals(0.0, Math.toDegrees(InternalCoordinates.vectorAngle(x, 0, 1, 0)), 1e-12);
    }

    @Test
    void transAndCisTorsions() {
        double[] trans = {1, 0, 0, 0, 0, 0, 0, 0, 1, -1, 0, 1};
        assertEquals(180.0, Math.toDegrees(InternalCoordinates.torsion(trans, 0, 1, 2, 3)), 1e-12);
        double[] cis = {1, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 1};
        assertEquals(0.0, Math.toDegrees(InternalCoordinates.torsion(cis, 0, 1, 2, 3)), 1e-12);
    }

    @Test
    void nerfPlacesTheReferencePoint() {
        double[] x = {1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0};
        assertTrue(InternalCoordinates.place(x, 0, 1, 2, 3, 1.0, Math.PI / 2, Math.PI / 2));
        assertEquals(0.0, x[9], 1e-15);
        assertEquals(1.0, x[10], 1e-15);
        assertEquals(1.0, x[11], 1e-15);
    }

    @Test
    void zeroLengthPutsThePointOnItsParent() {
        double[] x = {1, 0, 0, 0, 0, 0, 0, 0, 1, 9, 9, 9};
        InternalCoordinates.place(x, 0, 1, 2, 3, 0.0, 1.0, 2.0);
        assertEquals(0.0, x[9]);
        assertEquals(0.0, x[10]);
        assertEquals(1.0, x[11]);
    }

    /** Points → (R, ζ, ω) → NeRF → the same point. */
    @Property(tries = 2000)
    void nerfInvertsTheAngles(@ForAll @DoubleRange(min = -10, max = 10) double ax,
            @ForAll @DoubleRange(min = -10, max = 10) double ay, @ForAll @DoubleRange(min = -10, max = 10) double az,
            @ForAll @DoubleRange(min = -10, max = 10) double bx, @ForAll @DoubleRange(min = -10, max = 10) double by,
            @ForAll @DoubleRange(min = -10, max = 10) double bz, @ForAll @DoubleRange(min = -10, max = 10) double cx,
            @ForAll @DoubleRange(min = -10, max = 10) double cy, @ForAll @DoubleRange(min = -10, max = 10) double cz,
            @ForAll @DoubleRange(min = -10, max = 10) double dx, @ForAll @DoubleRange(min = -10, max = 10) double dy,
            @ForAll @DoubleRange(min = -10, max = 10) double dz) {
        double[] x = {ax, ay, az, bx, by, bz, cx, cy, cz, dx, dy, dz};
        // keep away from collinear A, B, C and coincident points, where the torsion is undefined
        double[] ab = {bx - ax, by - ay, bz - az};
        double[] bc = {cx - bx, cy - by, cz - bz};
        double[] n = {ab[1] * bc[2] - ab[2] * bc[1], ab[2] * bc[0] - ab[0] * bc[2], ab[0] * bc[1] - ab[1] * bc[0]};
        double sin = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / (norm(ab) * norm(bc));
        Assume.that(sin > 1e-3);
        double length = Math.sqrt((dx - cx) * (dx - cx) + (dy - cy) * (dy - cy) + (dz - cz) * (dz - cz));
        Assume.that(length > 1e-6);
        double zeta = InternalCoordinates.vectorAngle(x, 1, 2, 3);
        double omega = InternalCoordinates.torsion(x, 0, 1, 2, 3);
        assertTrue(zeta >= 0 && zeta <= Math.PI);
        assertTrue(omega >= 0 && omega < 2 * Math.PI);
        double[] y = x.clone();
        y[9] = Double.NaN;
        y[10] = Double.NaN;
        y[11] = Double.NaN;
        assertTrue(InternalCoordinates.place(y, 0, 1, 2, 3, length, zeta, omega));
        double tol = 1e-9 * (1 + norm(x));
        assertEquals(dx, y[9], tol);
        assertEquals(dy, y[10], tol);
        assertEquals(dz, y[11], tol);
    }

    /** (ζ, ω) → NeRF → angles gives back (ζ, ω). */
    @Property(tries = 1000)
    void anglesSurviveNerf(@ForAll @DoubleRange(min = 0.01, max = 3.13) double zeta,
            @ForAll @DoubleRange(min = 0, max = 6.28) double omega, @ForAll @DoubleRange(min = 0.1, max = 5) double r) {
        double[] x = {1, 0.3, -0.2, 0, 0, 0, 0.1, 0.2, 1.5, 0, 0, 0};
        InternalCoordinates.place(x, 0, 1, 2, 3, r, zeta, omega);
        assertEquals(zeta, InternalCoordinates.vectorAngle(x, 1, 2, 3), 1e-9);
        double back = InternalCoordinates.torsion(x, 0, 1, 2, 3);
        double diff = Math.abs(back - omega);
        assertTrue(Math.min(diff, 2 * Math.PI - diff) < 1e-9, () -> "omega " + omega + " came back as " + back);
    }

    private static double norm(double[] v) {
        double s = 0;
        for (double a : v) {
            s += a * a;
        }
        return Math.sqrt(s);
    }
}
