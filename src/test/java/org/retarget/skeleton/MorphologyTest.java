package org.retarget.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class MorphologyTest {
    private static final List<Channel> ROT = List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);

    /** A CMU-like upper body: Hips → Spine → (LeftShoulder → LeftArm → LeftForeArm → LeftHand, same right, Neck → Head). */
    static Skeleton body() {
        Skeleton.Builder b = Skeleton.builder();
        int hips = b.addJoint("Hips", -1, 0, 0, 0, List.of(Channel.X_POSITION, Channel.Y_POSITION,
                Channel.Z_POSITION, Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION));
        int spine = b.addJoint("Spine", hips, 0, 5, 0, ROT);
        for (String side : new String[] {"Left", "Right"}) {
            double sx = side.equals("Left") ? 1 : -1;
            int sh = b.addJoint(side + "Shoulder", spine, 0, 0, 0, ROT);
            int arm = b.addJoint(side + "Arm", sh, sx * 2, 0, 0, ROT);
            int fore = b.addJoint(side + "ForeArm", arm, sx * 3, 0, 0, ROT);
            int hand = b.addJoint(side + "Hand", fore, sx * 3, 0, 0, ROT);
            b.addEndSite(hand, sx, 0, 0);
        }
        int neck = b.addJoint("Neck", spine, 0, 1, 0, ROT);
        int head = b.addJoint("Head", neck, 0, 1, 0, ROT);
        b.addEndSite(head, 0, 2, 0);
        for (String side : new String[] {"Left", "Right"}) {
            double sx = side.equals("Left") ? 1 : -1;
            int up = b.addJoint(side + "UpLeg", hips, sx, -1, 0, ROT);
            int leg = b.addJoint(side + "Leg", up, 0, -4, 0, ROT);
            int foot = b.addJoint(side + "Foot", leg, 0, -4, 0, ROT);
            b.addEndSite(foot, 0, 0, 1);
        }
        return b.build();
    }

    private static double factorOf(Morphology m, String name) {
        Skeleton s = m.source();
        int v = s.indexOf(name);
        return s.boneLength(v) == 0 ? m.factor(v) : m.target().boneLength(v) / s.boneLength(v);
    }

    @Test
    void parseReadsNameAndFactor() {
        assertEquals(new MorphologySpec("mixamorig:LeftArm", 0.7), MorphologySpec.parse("mixamorig:LeftArm=0.7"));
        assertEquals(new MorphologySpec("Left*", 1.1), MorphologySpec.parse(" Left* = 1.1 "));
        assertEquals("the factor in \"a=0\" must be a number from 1e-6 to 1e6, was \"0\"",
                assertThrows(MorphologyException.class, () -> MorphologySpec.parse("a=0")).getMessage());
        assertEquals("the factor in \"a=NaN\" must be a number from 1e-6 to 1e6, was \"NaN\"",
                assertThrows(MorphologyException.class, () -> MorphologySpec.parse("a=NaN")).getMessage());
        assertEquals("the factor in \"a=Infinity\" must be a number from 1e-6 to 1e6, was \"Infinity\"",
                assertThrows(MorphologyException.class, () -> MorphologySpec.parse("a=Infinity")).getMessage());
        assertEquals("a scale needs a name before '=', e.g. shoulders=0.7",
                assertThrows(MorphologyException.class, () -> MorphologySpec.parse("=2")).getMessage());
    }

    @Test
    void groupsScaleTheirBonesOnly() {
        Morphology m = Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("shoulders=0.5"),
                MorphologySpec.parse("forearms=2")));
        assertEquals(0.5, factorOf(m, "LeftArm"), 1e-12);
        assertEquals(0.5, factorOf(m, "RightArm"), 1e-12);
        assertEquals(2, factorOf(m, "LeftHand"), 1e-12);
        assertEquals(2, factorOf(m, "RightHand"), 1e-12);
        for (String unchanged : new String[] {"LeftForeArm", "Spine", "Neck", "Head", "LeftLeg", "LeftShoulder"}) {
            assertEquals(1, factorOf(m, unchanged), 1e-12, unchanged);
        }
        assertTrue(m.changesAnything());
        assertFalse(Morphology.identity(body()).changesAnything());
    }

    @Test
    void withBoneOfUndoesTheEditsOnOneBone() {
        Morphology before = Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("all=0.5")));
        Morphology after = before.scaled(List.of(MorphologySpec.parse("all=3")));
        int arm = after.target().indexOf("LeftForeArm");
        Morphology kept = after.withBoneOf(before, arm);
        assertEquals(0.5, factorOf(kept, "LeftForeArm"), 1e-12);
        assertEquals(1.5, factorOf(kept, "RightForeArm"), 1e-12);
        for (int a = 0; a < 3; a++) {
            assertEquals(before.target().offset(arm, a), kept.target().offset(arm, a), 0.0);
        }
        assertEquals(1.5, factorOf(after, "LeftForeArm"), 1e-12);
    }

    @Test
    void editsComposeInOrder() {
        Morphology m = Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("all=2"),
                MorphologySpec.parse("LeftArm=0.25")));
        assertEquals(0.5, factorOf(m, "LeftForeArm"), 1e-12);
        assertEquals(2, factorOf(m, "RightForeArm"), 1e-12);
        assertEquals(0, m.target().offset(0, 1), 0.0);
    }

    @Test
    void globsMatchJointNames() {
        Morphology m = Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("Left*Arm=3")));
        assertEquals(3, factorOf(m, "LeftForeArm"), 1e-12);
        assertEquals(3, factorOf(m, "LeftHand"), 1e-12);
        assertEquals(1, factorOf(m, "LeftArm"), 1e-12);
        assertEquals(1, factorOf(m, "RightHand"), 1e-12);
        Morphology q = Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("[LR]*Leg=0.5")));
        assertEquals(0.5, factorOf(q, "LeftFoot"), 1e-12);
        assertEquals(0.5, factorOf(q, "RightFoot"), 1e-12);
        assertEquals(0.5, factorOf(q, "LeftLeg"), 1e-12);
        assertEquals(1, factorOf(q, "LeftUpLeg"), 1e-12);
    }

    @Test
    void unknownNamesListJointsAndGroups() {
        MorphologyException e = assertThrows(MorphologyException.class,
                () -> Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("Collar=2"))));
        assertTrue(e.getMessage().startsWith("no joint or bone group named \"Collar\"; joints are Hips, Spine,"
                + " LeftShoulder,"), e.getMessage());
        assertTrue(e.getMessage().contains("; bone groups are shoulders, upper-arms, forearms, hands, arms, thighs,"
                + " shins, feet, legs, spine, neck, head, all (resolving here: "), e.getMessage());
        MorphologyException g = assertThrows(MorphologyException.class,
                () -> Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("Q*=2"))));
        assertTrue(g.getMessage().startsWith("no joint matches the pattern \"Q*\"; joints are "), g.getMessage());
        MorphologyException end = assertThrows(MorphologyException.class,
                () -> Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("Head_End=2"))));
        assertEquals("\"Head_End\" is an End Site: no bone starts at it; the bone Head→Head_End starts at Head",
                end.getMessage());
        MorphologyException j = assertThrows(MorphologyException.class,
                () -> Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("joint:shoulders=2"))));
        assertTrue(j.getMessage().startsWith("no joint named \"shoulders\"; joints are Hips, Spine,"), j.getMessage());
        MorphologyException group = assertThrows(MorphologyException.class,
                () -> Morphology.identity(body()).scaled(List.of(MorphologySpec.parse("group:Spine=2"))));
        assertTrue(group.getMessage().startsWith("no bone group named \"Spine\"; joints are Hips, Spine,"),
                group.getMessage());
    }

    @Test
    void aJointNamedLikeADifferentGroupIsAmbiguous() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("root", -1, 0, 0, 0, ROT);
        int spine = b.addJoint("spine", root, 0, 1, 0, ROT);
        int chest = b.addJoint("chest", spine, 0, 1, 0, ROT);
        for (String side : new String[] {"l", "r"}) {
            int c = b.addJoint(side + "collar", chest, 0, 0, 0, ROT);
            int u = b.addJoint(side + "uparm", c, 1, 0, 0, ROT);
            int f = b.addJoint(side + "forearm", u, 1, 0, 0, ROT);
            b.addEndSite(f, 1, 0, 0);
        }
        Skeleton s = b.build();
        Morphology m = Morphology.identity(s);
        assertEquals("\"spine\" is both a joint and a bone group; write joint:spine or group:spine",
                assertThrows(MorphologyException.class, () -> m.bones("spine")).getMessage());
        assertEquals(List.of(s.indexOf("chest")), m.bones("joint:spine"));
        assertEquals(List.of(s.indexOf("spine"), s.indexOf("chest")), m.bones("group:spine"));
    }

    @Test
    void targetOffsetsComeByName() {
        Skeleton a = body();
        Morphology twice = Morphology.identity(a).scaled(List.of(MorphologySpec.parse("all=2")));
        Morphology m = Morphology.identity(a).withOffsetsOf(twice.target(), "big.bvh");
        assertEquals(2, m.factor(a.indexOf("LeftHand")), 1e-12);
        assertEquals(2, m.factor(a.indexOf("LeftArm")), 1e-12);
        assertEquals(1, m.factor(a.indexOf("LeftShoulder")), 1e-12);
        for (int v = 1; v < a.vertexCount(); v++) {
            for (int k = 0; k < 3; k++) {
                assertEquals(2 * a.offset(v, k), m.target().offset(v, k), 1e-12);
            }
        }
    }
}
