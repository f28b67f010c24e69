package org.retarget.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class ContactsRealFilesTest {

    static Motion read(String relative) {
        Path p = SharedBvhData.file(relative);
        return BvhReader.read(p).motion();
    }

    @Test
    void cmuPartsByName() {
        Skeleton s = read("cmu/05_20.bvh").skeleton();
        ContactPart[] parts = Contacts.parts(s);
        assertEquals(ContactPart.HAND, parts[s.indexOf("LeftHand")]);
        assertEquals(ContactPart.HAND, parts[s.indexOf("RThumb_End")]);
        assertEquals(ContactPart.HAND, parts[s.indexOf("LeftHandIndex1_End")]);
        assertEquals(ContactPart.HEAD, parts[s.indexOf("Head")]);
        assertEquals(ContactPart.HEAD, parts[s.indexOf("Head_End")]);
        assertEquals(ContactPart.KNEE, parts[s.indexOf("LeftLeg")]);
        assertEquals(ContactPart.FOOT, parts[s.indexOf("RightToeBase_End")]);
        for (String none : List.of("Hips", "LHipJoint", "LeftUpLeg", "LowerBack", "Spine1", "Neck1", "LeftShoulder",
                "LeftArm", "RightForeArm")) {
            assertEquals(ContactPart.NONE, parts[s.indexOf(none)], none);
        }
    }

    /** With every name replaced by a meaningless one, the tree's shape alone finds the same extremities. */
    @Test
    void cmuPartsByTreeRoleAlone() {
        Skeleton s = read("cmu/05_20.bvh").skeleton();
        Skeleton anonymous = anonymised(s);
        ContactPart[] byRole = Contacts.parts(anonymous);
        assertEquals(ContactPart.HAND, byRole[s.indexOf("LeftHandIndex1_End")]);
        assertEquals(ContactPart.HAND, byRole[s.indexOf("LeftHandIndex1")]);
        assertEquals(ContactPart.HAND, byRole[s.indexOf("RThumb_End")]);
        assertEquals(ContactPart.HEAD, byRole[s.indexOf("Head_End")]);
        assertEquals(ContactPart.HEAD, byRole[s.indexOf("Head")]);
        assertEquals(ContactPart.FOOT, byRole[s.indexOf("LeftToeBase_End")]);
        assertEquals(ContactPart.FOOT, byRole[s.indexOf("RightToeBase")]);
        assertEquals(ContactPart.KNEE, byRole[s.indexOf("LeftLeg")]);
        assertEquals(ContactPart.KNEE, byRole[s.indexOf("RightLeg")]);
        for (String none : List.of("Hips", "Spine1", "Neck", "LeftArm", "LeftForeArm", "RightUpLeg")) {
            assertEquals(ContactPart.NONE, byRole[s.indexOf(none)], none);
        }
    }

    /**
     * Rest poses that are not a T-pose standing up (LaFAN1 lies along x, ACCAD's arms reach past the
     * head along the spine): the head chain is still told from the arms, as the odd one out of the
     * chest's three subtrees.
     */
    @Test
    void treeRoleFindsTheHeadWhateverTheRestPose() {
        for (String f : List.of("other/lafan1/bvhio_file1_lafan1.bvh", "other/accad/accad_Male1_B3_Walk.bvh")) {
            Skeleton s = read(f).skeleton();
            ContactPart[] byName = Contacts.parts(s);
            ContactPart[] byRole = Contacts.parts(anonymised(s));
            for (String v : List.of("Head", "Head_End", "LeftHand", "LeftHand_End", "RightHand", "RightHand_End",
                    "LeftToe_End", "RightToe_End")) {
                if (s.contains(v)) {
                    assertEquals(byName[s.indexOf(v)], byRole[s.indexOf(v)], f + " " + v);
                }
            }
            assertEquals(ContactPart.HEAD, byRole[s.indexOf("Head_End")], f);
        }
    }

    @Test
    void otherConventionsFindHandsHeadAndFeet() {
        for (String f : List.of("other/cmu_daz/threejs_pirouette.bvh", "other/perception_neuron/pierreledez_scene_neuron59.bvh",
                "other/rokoko/animdrawings_rokoko_jesse_dance.bvh", "other/cmu_asfnames/imusim_16_15_cmu_asf_names.bvh",
                "other/lafan1/bvhio_file1_lafan1.bvh", "other/misc/bvhfilesjl_Example_J_L_Hip.bvh",
                "other/ipisoft/javabvhparser_7256.bvh", "cmu/variants/131_01_max.bvh")) {
            Skeleton s = read(f).skeleton();
            ContactPart[] parts = Contacts.parts(s);
            for (ContactPart p : List.of(ContactPart.HAND, ContactPart.HEAD, ContactPart.KNEE, ContactPart.FOOT)) {
                long count = java.util.Arrays.stream(parts).filter(x -> x == p).count();
                assertTrue(count >= (p == ContactPart.HEAD ? 1 : 2), f + ": " + count + " " + p + " vertices");
            }
            assertTrue(Contacts.candidatePairs(s, 4)[0].length > 0, f);
        }
    }

    /**
     * Real CMU clips have no pair within the default 0.05 × height (joint centres sit inside the
     * flesh: in 05_20 the closest pair, the toes, is at 0.068 × height), so this uses 0.1 × height.
     */
    @Test
    void danceClipSpansAreConsistent() {
        Motion m = read("cmu/05_20.bvh");
        assertTrue(Contacts.detect(m).isEmpty(), "no pair within 0.05 × height in 05_20");
        ContactOptions options = ContactOptions.defaults().withThresholdFraction(0.1);
        List<ContactSpan> spans = Contacts.detect(m, options);
        assertFalse(spans.isEmpty());
        assertTrue(spans.stream().anyMatch(c -> c.nameA().equals("LeftFoot") && c.nameB().equals("RightFoot")),
                spans.toString());
        assertEquals(spans, Contacts.detect(m.skeleton(), ForwardKinematics.positionsOfAllFrames(m), options));
        double threshold = Contacts.threshold(m.skeleton(), options);
        for (ContactSpan c : spans) {
            assertTrue(c.minDistance() < threshold, c.toString());
            assertTrue(c.firstFrame() <= c.minFrame() && c.minFrame() <= c.lastFrame(), c.toString());
            assertTrue(m.skeleton().tree().edges(c.vertexA(), c.vertexB()) >= 4, c.toString());
            PairDistance again = Contacts.measure(c, m);
            assertEquals(c.minDistance(), again.min(), 1e-9 * threshold);
        }
        // spans of one pair never overlap and are separated by more than the merge gap
        for (int i = 0; i < spans.size(); i++) {
            for (int j = i + 1; j < spans.size(); j++) {
                ContactSpan a = spans.get(i);
                ContactSpan b = spans.get(j);
                if (a.vertexA() == b.vertexA() && a.vertexB() == b.vertexB()) {
                    assertTrue(b.firstFrame() - a.lastFrame() - 1 > ContactOptions.DEFAULT_MERGE_GAP_FRAMES, a + " " + b);
                }
            }
        }
    }

    /**
     * In 13_26 (directing traffic) the right hand comes to the top of the head around frame 1327
     * (seen in the clip): the span holds it, and its closest frame is the one where the two vertices'
     * forward-kinematics distance is smallest over the span, found here by a search of its own.
     */
    @Test
    void trafficClipHandToHead() {
        Motion m = read("cmu/13_26_gzcommon.bvh");
        List<ContactSpan> spans = Contacts.detect(m, ContactOptions.defaults().withThresholdFraction(0.11));
        ContactSpan c = ContactsTest.only(spans, "Head_End", "RightHandIndex1_End");
        assertTrue(c.firstFrame() <= 1327 && 1327 <= c.lastFrame(), c.toString());
        ForwardKinematics fk = new ForwardKinematics(m.skeleton());
        int head = m.skeleton().indexOf("Head_End");
        int hand = m.skeleton().indexOf("RightHandIndex1_End");
        int closest = -1;
        double smallest = Double.POSITIVE_INFINITY;
        for (int t = c.firstFrame(); t <= c.lastFrame(); t++) {
            double d = ForwardKinematics.distance(fk.compute(m.frame(t)).positions(), head, hand);
            if (d < smallest) {
                smallest = d;
                closest = t;
            }
        }
        assertEquals(closest, c.minFrame());
        assertTrue(Math.abs(closest - 1327) <= 15, "near the frame seen in the clip: " + closest);
    }

    static Skeleton anonymised(Skeleton s) {
        Skeleton.Builder b = Skeleton.builder();
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.isEndSite(v)) {
                b.addEndSite(s.parent(v), s.offset(v, 0), s.offset(v, 1), s.offset(v, 2));
            } else {
                b.addJoint("j" + v, s.parent(v), s.offset(v, 0), s.offset(v, 1), s.offset(v, 2), s.channels(v));
            }
        }
        return b.build();
    }
}
