package org.retarget.skeleton;

/** One BVH channel: a translation or a rotation about one coordinate axis. */
public enum Channel {
    X_POSITION("Xposition", 0, false),
    Y_POSITION("Yposition", 1, false),
    Z_POSITION("Zposition", 2, false),
    X_ROTATION("Xrotation", 0, true),
    Y_ROTATION("Yrotation", 1, true),
    Z_ROTATION("Zrotation", 2, true);

    private final String bvhName;
    private final int axis;
    private final boolean rotation;

    Channel(String bvhName, int axis, boolean rotation) {
        this.bvhName = bvhName;
        this.axis = axis;
        this.rotation = rotation;
    }

    /** The name as written in a BVH {@code CHANNELS} line, e.g. {@code Zrotation}. */
    public String bvhName() {
        return bvhName;
    }

    /** 0, 1 or 2 for x, y or z. */
    public int axis() {
        return axis;
    }

    public boolean isRotation() {
        return rotation;
    }

    /** The channel with this BVH name, case-insensitively; throws naming the accepted names. */
    public static Channel fromBvhName(String name) {
        for (Channel c : values()) {
            if (c.bvhName.equalsIgnoreCase(name)) {
                return c;
            }
        }
        throw new IllegalArgumentException("unknown channel \"" + name
                + "\", expected one of Xposition Yposition Zposition Xrotation Yrotation Zrotation");
    }
}
