package org.retarget.analysis;

import java.util.Locale;
import org.retarget.skeleton.BoneGroups;

/** How {@code retarget stats} pools the joints of different skeletons. */
public enum JointGrouping {
    /** By exact joint name (End Sites as {@code <parent>_End}). */
    NAME("name"),
    /**
     * By the side and the name as {@link BoneGroups#normalise} reads it (namespace, rig prefixes and
     * side words dropped), so {@code mixamorig:LeftHand}, {@code lHand}, {@code CC_Base_L_Hand} and
     * {@code LeftHand} all pool as {@code left hand}. It pools like-named joints across naming
     * conventions; joints named differently for the same anatomy (CMU LeftArm, Daz lShldr) stay apart.
     */
    NORMALISED("normalised");

    private final String optionName;

    JointGrouping(String optionName) {
        this.optionName = optionName;
    }

    public String optionName() {
        return optionName;
    }

    /** The grouping with this command-line name; throws naming the accepted ones. */
    public static JointGrouping fromOptionName(String name) {
        for (JointGrouping g : values()) {
            if (g.optionName.equals(name.toLowerCase(Locale.ROOT))) {
                return g;
            }
        }
        throw new IllegalArgumentException("unknown grouping \"" + name + "\", expected name or normalised");
    }

    /** The group a vertex of this name falls in. */
    public String key(String vertexName) {
        if (this == NAME) {
            return vertexName;
        }
        String normal = BoneGroups.normalise(vertexName);
        String side = side(vertexName);
        return side.isEmpty() ? normal : side + " " + normal;
    }

    /** "left", "right" or "" from the name's words (Left, L, l, R, right, …; camelCase humps split). */
    static String side(String name) {
        String s = name.substring(name.lastIndexOf(':') + 1);
        for (String token : s.split("[^A-Za-z0-9]+|(?<=[a-z])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")) {
            String t = token.toLowerCase(Locale.ROOT);
            if (t.equals("left") || t.equals("l")) {
                return "left";
            }
            if (t.equals("right") || t.equals("r")) {
                return "right";
            }
        }
        return "";
    }

    @Override
    public String toString() {
        return optionName;
    }
}
