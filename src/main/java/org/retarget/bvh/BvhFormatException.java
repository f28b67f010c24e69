package org.retarget.bvh;

/**
 * A BVH file that cannot be read: the message is one line, {@code FILE:LINE: what was expected, what
 * was found}. The only exception the reader throws for bad content.
 */
public final class BvhFormatException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final String source;
    private final int line;
    private final String detail;

    public BvhFormatException(String source, int line, String detail) {
        super(source + ":" + line + ": " + detail);
        this.source = source;
        this.line = line;
        this.detail = detail;
    }

    /** The file name as given to the reader. */
    public String source() {
        return source;
    }

    /** 1-based line number; 0 when the problem is the file as a whole. */
    public int line() {
        return line;
    }

    /** The message without file and line. */
    public String detail() {
        return detail;
    }
}
