package org.retarget.analysis;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.retarget.skeleton.BoneGroups;

/**
 * Picks the joints for the overview figures like the paper's Fig. 6 (Head, Hand) and Fig. 7 (Leg,
 * Foot). The paper names a plot by a body part; the angle ζ_v of a vertex v sits at its first
 * ancestor a1 (ζ of LeftFoot is the knee angle at LeftLeg), so the panel for a part shows the
 * joint whose ζ is measured at a joint of that name: Head → the head's End Site (ζ at Head),
 * Hand → a finger root (ζ at the wrist, LeftHand), Leg → LeftFoot (ζ at the knee, LeftLeg),
 * Foot → LeftToeBase (ζ at the ankle, LeftFoot). On CMU skeletons this is also the only reading
 * that gives a Leg panel: LeftUpLeg and LeftLeg are in R (LHipJoint has zero length and the
 * fictive root is no ancestor). Names are compared after {@link BoneGroups#normalise} (so lHand,
 * LeftHand and CC_Base_L_Hand all read "hand"); the joint with most samples is taken, the left one
 * of a mirrored pair.
 */
public final class PaperFigures {
    /** The parts of Figs. 6 and 7. */
    public static final List<String> PARTS = List.of("Head", "Hand", "Leg", "Foot");

    private PaperFigures() {
    }

    /** The joint to show for {@code part}, if the database has one with samples. */
    public static Optional<JointStatistics> choose(AngleDatabase database, String part) {
        String word = part.toLowerCase(Locale.ROOT);
        List<JointStatistics> exact = new ArrayList<>();
        List<JointStatistics> loose = new ArrayList<>();
        for (JointStatistics j : database.joints().values()) {
            if (j.samples() == 0) {
                continue;
            }
            String vertex = BoneGroups.normalise(j.angleVertex());
            if (vertex.equals(word)) {
                exact.add(j);
            } else if (vertex.contains(word) || BoneGroups.normalise(j.name()).equals(word)) {
                loose.add(j);
            }
        }
        Comparator<JointStatistics> order = Comparator.comparingLong(JointStatistics::samples).reversed()
                .thenComparing(j -> !isLeft(j.name()));
        List<JointStatistics> pool = exact.isEmpty() ? loose : exact;
        return pool.stream().min(order);
    }

    /** Whether a joint name reads as the left side: Left…, lHand, L_Hand, hand.L, hand_l. */
    static boolean isLeft(String name) {
        String n = name.substring(name.lastIndexOf(':') + 1);
        return n.toLowerCase(Locale.ROOT).contains("left") || n.matches("l[A-Z_].*") || n.matches(".*[_ .]L([_ .].*)?")
                || n.matches("(?i).*[_.]l");
    }
}
