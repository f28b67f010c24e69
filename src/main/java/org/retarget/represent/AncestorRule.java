package org.retarget.represent;

import java.util.Locale;

/**
 * Which vertices count as the ancestors p(v), (p∘p)(v), (p∘p∘p)(v) of a vertex in Section III.
 * Both readings leave out the fictive root v0 (the BVH ROOT has no ancestors).
 */
public enum AncestorRule {
    /**
     * Walk past zero-length bones: a parent that coincides with its own parent (OFFSET 0, as CMU's
     * LHipJoint, LowerBack, Neck, LeftShoulder, …) is one point with it, so each of the three
     * ancestors is at a position distinct from the next; every angle is then defined (default).
     */
    SKIP_ZERO_LENGTH("skip-zero-length"),
    /** The paper's words taken literally: the tree parents, coincident or not. */
    LITERAL("literal");

    private final String optionName;

    AncestorRule(String optionName) {
        this.optionName = optionName;
    }

    /** The name used on the command line. */
    public String optionName() {
        return optionName;
    }

    /** The rule with this command-line name; throws naming the accepted names. */
    public static AncestorRule fromOptionName(String name) {
        for (AncestorRule r : values()) {
            if (r.optionName.equals(name.toLowerCase(Locale.ROOT))) {
                return r;
            }
        }
        throw new IllegalArgumentException("unknown ancestor rule \"" + name
                + "\", expected skip-zero-length or literal");
    }

    @Override
    public String toString() {
        return optionName;
    }
}
