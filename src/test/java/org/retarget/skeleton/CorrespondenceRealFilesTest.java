package org.retarget.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;

/** The automatic correspondence from a CMU clip onto the shared files' other rigs, and map files. */
class CorrespondenceRealFilesTest {

    static Skeleton read(String file) {
        Path p = SharedBvhData.file(file);
        return BvhReader.readSkeleton(p);
    }

    /** Rig, and the character joints expected for the clip's LeftArm, LeftForeArm, RightUpLeg, RightFoot. */
    static Stream<Arguments> rigs() {
        return Stream.of(
                Arguments.of("other/rokoko/animdrawings_rokoko_jesse_dance.bvh", "LeftArm", "LeftForeArm", "RightUpLeg", "RightFoot"),
                Arguments.of("other/lafan1/bvhio_file1_lafan1.bvh", "LeftArm", "LeftForeArm", "RightUpLeg", "RightFoot"),
                Arguments.of("other/perception_neuron/pierreledez_scene_neuron59.bvh", "LeftArm", "LeftForeArm", "RightUpLeg", "RightFoot"),
                Arguments.of("other/daz/bvhfilesjl_DAZ3D_genesis_1frame.bvh", "lShldrBend", "lForearmBend", "rThighBend", "rFoot"),
                Arguments.of("other/reallusion_cc/iclone_cmu_002_01.bvh", "CC_Base_L_Upperarm", "CC_Base_L_Forearm", "CC_Base_R_Thigh", "CC_Base_R_Foot"),
                Arguments.of("other/mocopi/mcp_persor_jump.bvh", "l_up_arm", "l_low_arm", "r_up_leg", "r_foot"),
                Arguments.of("other/makehuman/mh_walk1.bvh", "UpArm_L", "LoArm_L", "UpLeg_R", "Foot_R"),
                Arguments.of("cmu/variants/131_01_max.bvh", "LeftShoulder", "LeftElbow", "RightHip", "RightAnkle"));
    }

    @ParameterizedTest
    @MethodSource("rigs")
    void cmuClipFindsEveryCoreJointOnTheRig(String rig, String leftArm, String leftForeArm, String rightThigh,
            String rightFoot) {
        Skeleton clip = read("cmu/05_20.bvh");
        Skeleton character = read(rig);
        Correspondence c = Correspondence.automatic(clip, character);
        assertEquals(java.util.List.of(), c.unmappedCore(), "core joints without a partner");
        assertEquals("LeftArm", clip.name(c.sourceOf(character.indexOf(leftArm))));
        assertEquals("LeftForeArm", clip.name(c.sourceOf(character.indexOf(leftForeArm))));
        assertEquals("RightUpLeg", clip.name(c.sourceOf(character.indexOf(rightThigh))));
        assertEquals("RightFoot", clip.name(c.sourceOf(character.indexOf(rightFoot))));
        // and back: the rig's clips onto CMU's skeleton need the same joints
        Correspondence back = Correspondence.automatic(character, clip);
        assertEquals(java.util.List.of(), back.unmappedCore());
        assertEquals(leftForeArm, character.name(back.sourceOf(clip.indexOf("LeftForeArm"))));
    }

    @Test
    void biped3dsMaxShoulderIsTheUpperArmAndCmuShoulderTheClavicle() {
        Map<String, Integer> max = BodyMap.of(read("cmu/variants/131_01_max.bvh")).landmarks();
        Skeleton maxRig = read("cmu/variants/131_01_max.bvh");
        assertEquals("LeftCollar", maxRig.name(max.get("left-clavicle")));
        assertEquals("LeftShoulder", maxRig.name(max.get("left-upper-arm")));
        Skeleton cmu = read("cmu/05_20.bvh");
        Map<String, Integer> mb = BodyMap.of(cmu).landmarks();
        assertEquals("LeftShoulder", cmu.name(mb.get("left-clavicle")));
        assertEquals("LeftArm", cmu.name(mb.get("left-upper-arm")));
        assertEquals("Hips", cmu.name(mb.get("pelvis")));
    }

    @Test
    void aFloorLevelRootIsNotThePelvis() {
        Skeleton cc = read("other/reallusion_cc/iclone_cmu_002_01.bvh");
        assertEquals("CC_Base_Hip", cc.name(BodyMap.of(cc).pelvis()));
    }

    @Test
    void spineChainsOfOtherLengthsPairByArcLength() {
        Skeleton clip = read("cmu/05_20.bvh");
        Skeleton mocopi = read("other/mocopi/mcp_persor_jump.bvh");
        Correspondence c = Correspondence.automatic(clip, mocopi);
        int mapped = 0;
        int previous = -1;
        for (String torso : java.util.List.of("torso_1", "torso_2", "torso_3", "torso_4", "torso_5", "torso_6")) {
            int s = c.sourceOf(mocopi.indexOf(torso));
            if (s >= 0) {
                mapped++;
                assertTrue(s > previous, torso + " maps down the chain: " + c.reason(mocopi.indexOf(torso)));
                previous = s;
            }
        }
        // CMU has LowerBack and Spine between pelvis and chest: at most two of six torso joints pair
        assertTrue(mapped >= 1 && mapped <= 2, "mapped " + mapped);
    }

    @Test
    void mapFileRoundTripsAndBadLinesNameFileAndLine() {
        Skeleton clip = read("cmu/05_20.bvh");
        Skeleton lafan = read("other/lafan1/bvhio_file1_lafan1.bvh");
        Correspondence auto = Correspondence.automatic(clip, lafan);
        Correspondence again = Correspondence.parse(auto.format("a.bvh", "b.bvh", ""), "map.tsv", clip, lafan);
        for (int v = 0; v < lafan.vertexCount(); v++) {
            assertEquals(auto.sourceOf(v), again.sourceOf(v));
        }
        assertEquals("map.tsv:2: expected TARGET<TAB>SOURCE (a joint of the character, a tab, a joint of the clip"
                + " or -), found \"Hips Hips\"", assertThrows(MapFormatException.class,
                    () -> Correspondence.parse("# x\nHips Hips\n", "map.tsv", clip, lafan)).getMessage());
        assertTrue(assertThrows(MapFormatException.class,
                () -> Correspondence.parse("Hipz\tHips\n", "map.tsv", clip, lafan)).getMessage()
                .startsWith("map.tsv:1: expected a joint of the character, found \"Hipz\" (joints: Hips, LeftUpLeg,"));
        assertEquals("map.tsv:2: expected each character joint once, found \"Hips\" again (first on line 1)",
                assertThrows(MapFormatException.class,
                    () -> Correspondence.parse("Hips\tHips\nHips\t-\n", "map.tsv", clip, lafan)).getMessage());
        assertEquals("map.tsv:2: expected each clip joint once, found \"Hips\" again (first on line 1)",
                assertThrows(MapFormatException.class,
                    () -> Correspondence.parse("Hips\tHips\nSpine\tHips\n", "map.tsv", clip, lafan)).getMessage());
        assertTrue(assertThrows(MapFormatException.class,
                () -> Correspondence.parse("Hips\tLeftFoot\nLeftUpLeg\tLeftUpLeg\n", "map.tsv", clip, lafan))
                .getMessage().startsWith("map.tsv:1: expected the tree's order, found Hips → LeftFoot, whose nearest mapped"
                        + " ancestor is none in the character but LeftUpLeg in the clip"));
    }

    /** CMU's rig under Unreal mannequin and Mixamo names (the shared data has no such files). */
    @Test
    void unrealMannequinAndMixamoNamesFindTheirLandmarks() throws java.io.IOException {
        Path p = SharedBvhData.file("cmu/05_20.bvh");
        String text = Files.readString(p);
        String hierarchy = text.substring(0, text.indexOf("MOTION"));
        String[][] unreal = {{"Hips", "pelvis"}, {"LeftUpLeg", "thigh_l"}, {"RightUpLeg", "thigh_r"}, {"LeftLeg", "calf_l"},
            {"RightLeg", "calf_r"}, {"LeftFoot", "foot_l"}, {"RightFoot", "foot_r"}, {"LeftToeBase", "ball_l"},
            {"RightToeBase", "ball_r"}, {"LowerBack", "spine_01"}, {"Spine1", "spine_03"}, {"Spine", "spine_02"},
            {"Neck1", "neck_02"}, {"Neck", "neck_01"}, {"Head", "head"}, {"LeftShoulder", "clavicle_l"},
            {"RightShoulder", "clavicle_r"}, {"LeftArm", "upperarm_l"}, {"RightArm", "upperarm_r"},
            {"LeftForeArm", "lowerarm_l"}, {"RightForeArm", "lowerarm_r"}, {"LeftHand", "hand_l"},
            {"RightHand", "hand_r"}};
        String ue = hierarchy;
        for (String[] r : unreal) {
            ue = ue.replaceAll("(ROOT|JOINT) " + r[0] + "\\b", "$1 " + r[1]);
        }
        String mixamo = hierarchy.replaceAll("(ROOT|JOINT) (\\S+)", "$1 mixamorig1:$2");
        Skeleton clip = BvhReader.readSkeleton(p);
        for (String rig : new String[] {ue, mixamo}) {
            Skeleton character = BvhReader.parseSkeleton("renamed.bvh", rig.getBytes(java.nio.charset.StandardCharsets.UTF_8));
            Correspondence c = Correspondence.automatic(clip, character);
            assertEquals(java.util.List.of(), c.unmappedCore());
            for (String[] r : unreal) {
                String name = rig == ue ? r[1] : "mixamorig1:" + r[0];
                assertEquals(r[0], clip.name(c.sourceOf(character.indexOf(name))), name + ": " + c.reason(character.indexOf(name)));
            }
        }
    }
}
