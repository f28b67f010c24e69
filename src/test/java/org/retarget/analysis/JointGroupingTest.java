package org.retarget.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.represent.AncestorRule;

class JointGroupingTest {

    @Test
    void handsOfFourConventionsPoolAsOne() {
        for (String name : List.of("mixamorig:LeftHand", "lHand", "CC_Base_L_Hand", "LeftHand", "Bip01 L Hand")) {
            assertEquals("left hand", JointGrouping.NORMALISED.key(name), name);
        }
        assertEquals("right thumb", JointGrouping.NORMALISED.key("RThumb"));
        assertEquals("head", JointGrouping.NORMALISED.key("Head"));
        assertNotEquals(JointGrouping.NORMALISED.key("LeftHand"), JointGrouping.NORMALISED.key("RightHand"));
        assertEquals("LeftHand", JointGrouping.NAME.key("LeftHand"));
    }

    @Test
    void normalisedGroupingPoolsCmuAndDazHands() {
        AngleDatabase db = DatabaseSamplerTest.sample(new SamplingOptions(1.0, 1, 1, 2, AncestorRule.SKIP_ZERO_LENGTH,
                JointGrouping.NORMALISED), List.of("cmu/01_02_25frames.bvh", "cmu/variants/05_20_daz.bvh"));
        JointStatistics hand = db.joint("left hand").orElseThrow();
        assertEquals(2, hand.files(), "LeftHand (CMU) and lHand (Daz)");
        assertEquals(db.frames(), hand.samples());
    }
}
