package org.retarget.skeleton;

/** A joint-map file that cannot be read: one line {@code FILE:LINE: expected …, found …}. */
public final class MapFormatException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    public MapFormatException(String message) {
        super(message);
    }
}
