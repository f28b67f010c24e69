package org.retarget.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;

/** Which bone groups resolve on every real file under cmu/ and other/; the humanoid ones must. */
class BoneGroupsRealFilesTest {

    /** Not humanoid, or not a whole body: their groups are reported, not required. */
    static final Set<String> NOT_WHOLE_HUMANOIDS = Set.of(
            "other/quadruped_dog/rubtsov_mann_dog_D1_010_KAN01_002.bvh",
            "other/quadruped_dog/rubtsov_mann_dog_D1_ex04_KAN02_003.bvh",
            "other/truebones/ganimator_Crab-dance-long.bvh",
            "other/truebones/ganimator_Elephant-idle1.bvh",
            "other/cmu_asfnames/imusim_walk_lowerbody.bvh");

    /** Humanoid groups that cannot resolve on a file, with the reason seen in the file. */
    static final Map<String, Set<String>> UNRESOLVABLE = Map.of(
            // the arms leave the Spine joint directly: there is no clavicle joint
            "other/snu/eunhoj_sample-spin_15joints_XYZ.bvh", Set.of("shoulders"),
            "other/snu/eunhoj_sample-walk_15joints.bvh", Set.of("shoulders"),
            // the head joint is a leaf (no End Site): there is no bone below it
            "other/cmu_asfnames/animdrawings_cmu_new2_mawashigeri.bvh", Set.of("head"),
            "other/cmu_asfnames/animdrawings_cmu_new2_motorcycle.bvh", Set.of("head"));

    static List<Path> files() {
        return SharedBvhData.files("cmu", "other");
    }

    @Test
    void humanoidGroupsResolveOnEveryHumanoidFile() throws IOException {
        List<String> failures = new ArrayList<>();
        StringBuilder report = new StringBuilder();
        for (Path file : files()) {
            String rel = SharedBvhData.relative(file);
            Skeleton s = BvhReader.read(file).motion().skeleton();
            BoneGroups g = BoneGroups.of(s);
            report.append(String.format("%-75s arms %d legs %d  %s%n", rel, g.armCount(), g.legCount(),
                    String.join(" ", g.resolvedNames())));
            if (NOT_WHOLE_HUMANOIDS.contains(rel)) {
                continue;
            }
            if (g.armCount() != 2 || g.legCount() != 2) {
                failures.add(rel + ": " + g.armCount() + " arms, " + g.legCount() + " legs");
            }
            for (String group : new String[] {"shoulders", "upper-arms", "forearms", "thighs", "shins", "spine",
                "neck", "head", "all"}) {
                boolean excused = UNRESOLVABLE.getOrDefault(rel, Set.of()).contains(group);
                if (g.bones(group).isEmpty() != excused) {
                    failures.add(rel + ": " + group + (excused ? " resolves, though listed as unresolvable" : " does not resolve"));
                }
            }
        }
        assertTrue(failures.isEmpty(), String.join("\n", failures) + "\n\nbone groups per file:\n" + report);
    }

    @Test
    void cmuShouldersAreExactlyTheArmOffsets() throws IOException {
        Path file = SharedBvhData.file("cmu/01_01.bvh");
        Skeleton s = BvhReader.read(file).motion().skeleton();
        BoneGroups g = BoneGroups.of(s);
        assertEquals(List.of(s.indexOf("LeftArm"), s.indexOf("RightArm")), g.bones("shoulders"));
        assertEquals(List.of(s.indexOf("LeftForeArm"), s.indexOf("RightForeArm")), g.bones("upper-arms"));
        assertEquals(List.of(s.indexOf("LeftHand"), s.indexOf("RightHand")), g.bones("forearms"));
        assertEquals(List.of(s.indexOf("LeftLeg"), s.indexOf("RightLeg")), g.bones("thighs"));
        assertEquals(List.of(s.indexOf("LeftFoot"), s.indexOf("RightFoot")), g.bones("shins"));
        Morphology m = Morphology.identity(s).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        for (int v = 0; v < s.vertexCount(); v++) {
            boolean arm = s.name(v).equals("LeftArm") || s.name(v).equals("RightArm");
            for (int a = 0; a < 3; a++) {
                assertEquals((arm ? 0.7 : 1.0) * s.offset(v, a), m.target().offset(v, a), 1e-12, s.name(v));
            }
        }
    }

    @Test
    void otherConventionsPutTheClavicleWhereItIs() throws IOException {
        Map<String, List<String>> expected = Map.of(
                "cmu/variants/131_01_max.bvh", List.of("LeftShoulder", "RightShoulder"),
                "cmu/variants/05_20_daz.bvh", List.of("rShldr", "lShldr"),
                "other/ipisoft/javabvhparser_7256.bvh", List.of("RShoulder", "LShoulder"),
                "other/perception_neuron/pierreledez_scene_neuron59.bvh", List.of("RightArm", "LeftArm"),
                "other/rokoko/animdrawings_rokoko_jesse_dance.bvh", List.of("LeftArm", "RightArm"),
                "other/cmu_asfnames/imusim_16_15_cmu_asf_names.bvh", List.of("lhumerus", "rhumerus"),
                "other/mocopi/mcp_persor_jump.bvh", List.of("l_up_arm", "r_up_arm"));
        files();
        for (Map.Entry<String, List<String>> e : expected.entrySet()) {
            Skeleton s = SharedBvhData.motion(e.getKey()).skeleton();
            List<String> names = new ArrayList<>();
            for (int b : BoneGroups.of(s).bones("shoulders")) {
                names.add(s.name(b));
            }
            assertEquals(e.getValue(), names, e.getKey());
        }
    }

    /** Mixamo names are the Rokoko/MotionBuilder names in a {@code mixamorig:} namespace: same bones. */
    @Test
    void mixamoNamespaceResolvesLikeThePlainNames() throws IOException {
        files();
        Skeleton plain = SharedBvhData.motion("other/rokoko/animdrawings_rokoko_jesse_dance.bvh")
                .skeleton();
        Skeleton.Builder b = Skeleton.builder();
        for (int v = 0; v < plain.vertexCount(); v++) {
            if (plain.isEndSite(v)) {
                b.addEndSite(plain.parent(v), plain.offset(v, 0), plain.offset(v, 1), plain.offset(v, 2));
            } else {
                b.addJoint("mixamorig:" + plain.name(v), plain.parent(v), plain.offset(v, 0), plain.offset(v, 1),
                        plain.offset(v, 2), plain.channels(v));
            }
        }
        Skeleton mixamo = b.build();
        BoneGroups a = BoneGroups.of(plain);
        BoneGroups m = BoneGroups.of(mixamo);
        for (String g : BoneGroups.GROUP_NAMES) {
            assertEquals(a.bones(g), m.bones(g), g);
        }
        assertEquals("mixamorig:LeftShoulder→mixamorig:LeftArm", m.describe(m.bones("shoulders").get(0)));
    }
}
