package org.retarget.analysis.plot;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class CameraTest {
    private static double[] project(Camera c, double x, double y, double z) {
        double[] out = new double[3];
        c.project(x, y, z, out);
        return out;
    }

    @Test
    void frontLooksAtTheFaceFromPlusZ() {
        Camera c = Camera.parse("front", 1);
        // the character's left (+x) is on the picture's right, up is up, its front (+z) toward the camera
        assertArrayEquals(new double[] {1, 0, 0}, project(c, 1, 0, 0), 1e-12);
        assertArrayEquals(new double[] {0, 1, 0}, project(c, 0, 1, 0), 1e-12);
        assertArrayEquals(new double[] {0, 0, 1}, project(c, 0, 0, 1), 1e-12);
    }

    @Test
    void sideLooksFromTheLeftAndFrontPointsLeft() {
        Camera c = Camera.parse("side", 1);
        assertArrayEquals(new double[] {-1, 0, 0}, project(c, 0, 0, 1), 1e-12);
        assertArrayEquals(new double[] {0, 0, 1}, project(c, 1, 0, 0), 1e-12);
        assertEquals(c, Camera.parse("90", 1));
    }

    @Test
    void topLooksDownWithTheFrontAtTheBottom() {
        Camera c = Camera.parse("top", 1);
        assertArrayEquals(new double[] {0, -1, 0}, project(c, 0, 0, 1), 1e-12);
        assertArrayEquals(new double[] {0, 0, 1}, project(c, 0, 1, 0), 1e-12);
    }

    @Test
    void zUpTurnsTheWorld() {
        Camera c = Camera.parse("front", 2);
        assertArrayEquals(new double[] {0, 1, 0}, project(c, 0, 0, 1), 1e-12);
        // facing -y: a point in front of the character comes toward the camera
        assertArrayEquals(new double[] {0, 0, 1}, project(c, 0, -1, 0), 1e-12);
    }

    @Test
    void badViewsAreNamed() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Camera.parse("diagonal", 1));
        assertEquals("view must be front, side, back, top or an azimuth in degrees, was \"diagonal\"", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Camera.parse("front", 0));
    }
}
