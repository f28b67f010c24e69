package org.retarget.skeleton;

/** A morphology edit that cannot be applied (unknown name, bad factor, mismatched skeleton); one line. */
public final class MorphologyException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    public MorphologyException(String message) {
        super(message);
    }
}
