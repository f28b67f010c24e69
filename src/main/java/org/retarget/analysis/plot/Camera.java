package org.retarget.analysis.plot;

import java.util.Locale;

/**
 * An orthographic view of a motion. BVH has no up axis; the convention here is that of CMU files:
 * <b>Y up, the character facing +z, its left at +x</b> ({@code --up y}). With {@code --up z} the
 * world is first turned so that +z is up and the character faces −y (Blender's convention):
 * {@code (x, y, z) → (x, z, −y)}.
 *
 * <p>The camera turns about the up axis by the azimuth: {@code front} (0°) looks at the
 * character's front from +z, so its left is on the picture's right; {@code side} (90°) looks from
 * +x at its left side, its front pointing to the picture's left; {@code top} looks down from +up,
 * the character's front toward the bottom of the picture.
 *
 * @param azimuthDegrees turn of the camera about the up axis, counter-clockwise seen from above
 * @param top            whether the camera looks down the up axis (azimuth then turns the picture)
 * @param upAxis         1 for y up, 2 for z up
 */
public record Camera(double azimuthDegrees, boolean top, int upAxis) {

    public Camera {
        if (upAxis != 1 && upAxis != 2) {
            throw new IllegalArgumentException("up axis must be y (1) or z (2), was " + upAxis);
        }
        if (!Double.isFinite(azimuthDegrees)) {
            throw new IllegalArgumentException("azimuth must be a finite number of degrees, was " + azimuthDegrees);
        }
    }

    /** The front view with y up. */
    public static Camera front() {
        return new Camera(0, false, 1);
    }

    /**
     * Parses a view name ({@code front}, {@code side}, {@code back}, {@code top}) or an azimuth in
     * degrees (e.g. {@code 45}) and an up axis (1 for y, 2 for z).
     */
    public static Camera parse(String view, int axis) {
        if (axis != 1 && axis != 2) {
            throw new IllegalArgumentException("up axis must be 1 (y) or 2 (z), was " + axis);
        }
        return switch (view.toLowerCase(Locale.ROOT)) {
            case "front" -> new Camera(0, false, axis);
            case "side" -> new Camera(90, false, axis);
            case "back" -> new Camera(180, false, axis);
            case "top" -> new Camera(0, true, axis);
            default -> {
                try {
                    yield new Camera(Double.parseDouble(view), false, axis);
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException("view must be front, side, back, top or an azimuth in degrees,"
                            + " was \"" + view + "\"");
                }
            }
        };
    }

    /**
     * Projects world point {@code (x, y, z)} into {@code out}: picture right, picture up, and depth
     * toward the camera (larger is nearer), all in world units.
     */
    public void project(double x, double y, double z, double[] out) {
        double px = x;
        double py = upAxis == 1 ? y : z;
        double pz = upAxis == 1 ? z : -y;
        double a = Math.toRadians(azimuthDegrees);
        double c = Math.cos(a);
        double s = Math.sin(a);
        // turn the world by −azimuth about the up axis, so the camera sits on +z
        double rx = c * px - s * pz;
        double rz = s * px + c * pz;
        if (top) {
            out[0] = rx;
            out[1] = -rz;
            out[2] = py;
        } else {
            out[0] = rx;
            out[1] = py;
            out[2] = rz;
        }
    }

    /** A short name for labels: front, side, back, top or the azimuth. */
    public String describe() {
        String up = upAxis == 1 ? "y up" : "z up";
        if (top) {
            return "top view, " + up;
        }
        if (azimuthDegrees == 0) {
            return "front view, " + up;
        }
        if (azimuthDegrees == 90) {
            return "side view, " + up;
        }
        if (azimuthDegrees == 180) {
            return "back view, " + up;
        }
        return String.format(Locale.ROOT, "azimuth %s\u00b0, %s", trim(azimuthDegrees), up);
    }

    private static String trim(double d) {
        return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
    }
}
