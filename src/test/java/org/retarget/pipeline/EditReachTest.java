package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** What an edit reaches ({@link EditReach}) on a CMU skeleton, and what holding the rest does on real clips. */
class EditReachTest {
    private static Skeleton edited(Skeleton s, String... specs) {
        return Morphology.identity(s).scaled(Arrays.stream(specs).map(MorphologySpec::parse).toList()).target();
    }

    /** The joints at or below any of {@code tops}, by name. */
    private static boolean[] atOrBelow(Skeleton s, Set<String> tops) {
        boolean[] below = new boolean[s.vertexCount()];
        for (int v = 0; v < s.vertexCount(); v++) {
            int p = s.parent(v);
            below[v] = tops.contains(s.name(v)) || (p >= 0 && below[p]);
        }
        return below;
    }

    private static void assertFreeExactly(Skeleton s, boolean[] held, Set<String> tops) {
        boolean[] free = atOrBelow(s, tops);
        for (int v = 0; v < s.vertexCount(); v++) {
            assertEquals(free[v], !held[v], s.name(v) + " (" + v + ")");
        }
    }

    @Test
    void aLimbEditFreesTheJointAboveItsFirstEditedBoneAndEverythingBelow() {
        Skeleton s = SharedBvhData.motion("cmu/05_20.bvh").skeleton();
        // legs = thighs and shins: the OFFSETs of LeftLeg (below LeftUpLeg) and LeftFoot
        assertFreeExactly(s, EditReach.heldJoints(s, edited(s, "legs=0.8")), Set.of("LeftUpLeg", "RightUpLeg"));
        assertFreeExactly(s, EditReach.heldJoints(s, edited(s, "arms=1.2")), Set.of("LeftArm", "RightArm"));
        // shoulders = the OFFSET of LeftArm, below the clavicle joint LeftShoulder
        assertFreeExactly(s, EditReach.heldJoints(s, edited(s, "shoulders=0.7")), Set.of("LeftShoulder", "RightShoulder"));
    }

    @Test
    void aUniformScaleUnderAnEditCountsOnlyWhatDepartsFromIt() {
        Skeleton s = SharedBvhData.motion("cmu/05_20.bvh").skeleton();
        assertEquals(0.9, EditReach.uniformScale(s, edited(s, "all=0.9", "shoulders=0.7")), 1e-12);
        assertFreeExactly(s, EditReach.heldJoints(s, edited(s, "all=0.9", "shoulders=0.7")),
                Set.of("LeftShoulder", "RightShoulder"));
        assertFreeExactly(s, EditReach.heldJoints(s, edited(s, "all=0.9")), Set.of());
        assertFreeExactly(s, EditReach.heldJoints(s, s), Set.of());
    }

    @Test
    void aSpineEditHangingOffTheRootKeepsTheRootsOrientationAndTheLegs() {
        Skeleton s = SharedBvhData.motion("cmu/05_20.bvh").skeleton();
        // spine = root → chest, starting with the OFFSET of LowerBack below the root Hips: the reach
        // frees LowerBack and below, but the arms and the neck are world-held, so only the spine turns
        boolean[] held = EditReach.heldJoints(s, edited(s, "spine=1.2"));
        Set<String> spine = Set.of("LowerBack", "Spine", "Spine1");
        for (int v = 0; v < s.vertexCount(); v++) {
            assertEquals(!spine.contains(s.name(v)), held[v], s.name(v) + " (" + v + ")");
        }
    }

    @Test
    void aSpineEditBelowAStillRootFreesOnlyTheSpine() {
        // joint_Root (rotations only) at the origin, the translation on Hips below it; spine =
        // joint_Root → Hips, Hips → Spine, Spine → Chest: the first is the translation's, not a bone
        Motion m = SharedBvhData.motion("edge/channel_count/bvhio_test_root3channels.bvh");
        Skeleton s = m.skeleton();
        int hips = RootTranslation.translatedJoint(m);
        boolean[] held = EditReach.heldJoints(s, edited(s, "spine=1.2"), hips);
        Set<String> spine = Set.of("Spine", "Chest");
        for (int v = 0; v < s.vertexCount(); v++) {
            assertEquals(!spine.contains(s.name(v)), held[v], s.name(v) + " (" + v + ")");
        }
        // a legs edit: the thighs and below, as on a translated root
        assertFreeExactly(s, EditReach.heldJoints(s, edited(s, "legs=0.8"), hips), Set.of("UpperLeg_L", "UpperLeg_R"));
        // taking joint_Root for the body's root, the spine edit frees the hips too
        assertFalse(EditReach.heldJoints(s, edited(s, "spine=1.2"), 0)[hips]);
    }

    private static Set<String> worldHeld(Skeleton s, String... specs) {
        boolean[] world = EditReach.worldHeldJoints(s, edited(s, specs));
        Set<String> names = new java.util.TreeSet<>();
        for (int v = 0; v < world.length; v++) {
            if (world[v]) {
                names.add(s.name(v));
            }
        }
        return names;
    }

    /**
     * A trunk edit world-holds the top of each limb it frees without editing it; a limb edit none:
     * its freed limb stays free.
     */
    @Test
    void onlyATrunkEditWorldHoldsTheLimbsItFreesButDoesNotEdit() {
        Skeleton s = SharedBvhData.motion("cmu/05_20.bvh").skeleton();
        assertEquals(Set.of("LeftShoulder", "Neck", "RightShoulder"), worldHeld(s, "spine=1.2"));
        // neck = chest → head; CMU's first neck bone (Spine1 → Neck) has length 0, so the edit
        // frees Neck and below, not the chest: nothing is world-held
        assertEquals(Set.of(), worldHeld(s, "neck=1.2"));
        assertFreeExactly(s, EditReach.heldJoints(s, edited(s, "neck=1.2")), Set.of("Neck"));
        for (String[] edit : new String[][] {{"shoulders=0.7"}, {"shoulders=1.3"}, {"arms=1.2"}, {"legs=0.8"},
                {"all=0.9", "shoulders=0.7"}, {"all=0.9"}, {"hands=1.2"}}) {
            assertEquals(Set.of(), worldHeld(s, edit), String.join(" ", edit));
        }
    }

    /**
     * The whole pipeline on a real clip, spine 1.2: every arm and head bone keeps the source's world
     * direction (the output as written: after the smoothing and the floors), while the spine is
     * solved and the residual is below the transfer's.
     */
    @Test
    void aSpineEditKeepsEveryArmAndHeadBoneTheSourcesWorldDirection() {
        Motion m = SharedBvhData.motion("cmu/05_20.bvh").frames(0, 300);
        Skeleton s = m.skeleton();
        boolean[] limbs = atOrBelow(s, Set.of("LeftShoulder", "RightShoulder", "Neck"));
        boolean[] bones = new boolean[s.vertexCount()];
        boolean[] spine = new boolean[s.vertexCount()];
        for (int v = 0; v < s.vertexCount(); v++) {
            int p = s.parent(v);
            bones[v] = p >= 0 && limbs[p];
            spine[v] = p >= 0 && Set.of("LowerBack", "Spine", "Spine1").contains(s.name(p));
        }
        DgpRun run = run(m, DgpSettings.defaults(), RootTranslation.COPY, "spine=1.2");
        double limbError = largestDirectionDifference(m, run.output(), bones);
        assertTrue(limbError <= 1e-9, "an arm or head bone turned by " + limbError);
        assertTrue(largestDirectionDifference(m, run.output(), spine) > 1e-3, "the spine was solved");
        assertTrue(run.summary().residual() < run.summary().transferResidual(), run.summary().toString());
        // without world-holding (every joint free) the arms turn
        DgpRun free = run(m, DgpSettings.defaults().withEditReach(false), RootTranslation.COPY, "spine=1.2");
        assertTrue(largestDirectionDifference(m, free.output(), bones) > 1e-3);
    }

    /**
     * The same without smoothing, on a clip the clip floor moves toward the transfer (its solved
     * residual is above the transfer's): the floor derives the world-held joints' angles at every
     * fraction it tries, so the limbs keep the source's directions there too.
     */
    @Test
    void withoutSmoothingTheClipFloorKeepsTheWorldHeldLimbs() {
        Motion m = SharedBvhData.motion("other/brekel/brekel_kinect2_body1.bvh");
        Skeleton s = m.skeleton();
        boolean[] limbs = atOrBelow(s, worldHeld(s, "spine=1.2"));
        boolean[] bones = new boolean[s.vertexCount()];
        for (int v = 0; v < s.vertexCount(); v++) {
            bones[v] = s.parent(v) >= 0 && limbs[s.parent(v)];
        }
        DgpSettings unsmoothed = DgpSettings.defaults().withSmoothingFrames(0);
        DgpRun run = run(m, unsmoothed, RootTranslation.COPY, "spine=1.2");
        DgpRun unfloored = run(m, unsmoothed.withClipFloor(false), RootTranslation.COPY, "spine=1.2");
        assertTrue(unfloored.summary().residual() > unfloored.summary().transferResidual(),
                "the clip floor has something to do: " + unfloored.summary());
        double limbError = largestDirectionDifference(m, run.output(), bones);
        assertTrue(limbError <= 1e-9, "an arm or head bone turned by " + limbError);
    }

    private static DgpRun run(Motion m, DgpSettings settings, RootTranslation root, String spec) {
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse(spec)));
        return DistanceRetargeting.of(settings, AngleTransfer.of(root, 1)).run(m, morphology, i -> { });
    }

    /**
     * The largest difference, over frames and the bones of {@code bones}, between the unit world
     * directions of {@code a} and {@code b} (same skeleton).
     */
    private static double largestDirectionDifference(Motion a, Motion b, boolean[] bones) {
        Skeleton s = a.skeleton();
        int n = s.vertexCount();
        double[] xa = ForwardKinematics.positionsOfAllFrames(a);
        double[] xb = ForwardKinematics.positionsOfAllFrames(b);
        double worst = 0;
        for (int f = 0; f < a.frameCount(); f++) {
            for (int v = 0; v < n; v++) {
                int p = s.parent(v);
                if (p < 0 || !bones[v] || s.boneLength(v) == 0) {
                    continue;
                }
                double[] ua = new double[3];
                double[] ub = new double[3];
                double na = 0;
                double nb = 0;
                for (int c = 0; c < 3; c++) {
                    ua[c] = xa[3 * (f * n + v) + c] - xa[3 * (f * n + p) + c];
                    ub[c] = xb[3 * (f * n + v) + c] - xb[3 * (f * n + p) + c];
                    na += ua[c] * ua[c];
                    nb += ub[c] * ub[c];
                }
                for (int c = 0; c < 3; c++) {
                    worst = Math.max(worst, Math.abs(ua[c] / Math.sqrt(na) - ub[c] / Math.sqrt(nb)));
                }
            }
        }
        return worst;
    }

    private static boolean[] not(boolean[] a) {
        boolean[] r = new boolean[a.length];
        for (int i = 0; i < a.length; i++) {
            r[i] = !a[i];
        }
        return r;
    }

    @Test
    void aLegsEditLeavesEveryArmAndTorsoDirectionTheTransfers() {
        Motion m = SharedBvhData.motion("cmu/05_20.bvh").frames(0, 150);
        Skeleton s = m.skeleton();
        // the bones a held joint turns: those whose parent is not at or below a thigh joint
        boolean[] legs = atOrBelow(s, Set.of("LeftUpLeg", "RightUpLeg"));
        boolean[] rest = new boolean[s.vertexCount()];
        for (int v = 0; v < s.vertexCount(); v++) {
            rest[v] = s.parent(v) >= 0 && !legs[s.parent(v)];
        }
        DgpRun reach = run(m, DgpSettings.defaults().withEditReach(true), RootTranslation.SCALE, "legs=0.8");
        assertTrue(largestDirectionDifference(reach.output(), reach.transfer(), rest) <= 1e-9);
        assertTrue(largestDirectionDifference(reach.output(), reach.transfer(), legs) > 1e-3, "the legs were solved");
        assertTrue(reach.summary().residual() < reach.summary().transferResidual(), reach.summary().toString());
        // without the reach the arms and the torso turn too
        DgpRun all = run(m, DgpSettings.defaults().withEditReach(false), RootTranslation.SCALE, "legs=0.8");
        assertTrue(largestDirectionDifference(all.output(), all.transfer(), rest) > 1e-3);
    }

    @Test
    void aShouldersEditMovesNoLegAndNoTorsoVertex() {
        Motion m = SharedBvhData.motion("cmu/13_26_gzcommon.bvh").frames(0, 150);
        Skeleton s = m.skeleton();
        boolean[] arms = atOrBelow(s, Set.of("LeftShoulder", "RightShoulder"));
        DgpRun reach = run(m, DgpSettings.defaults().withEditReach(true), RootTranslation.COPY, "shoulders=0.7");
        double[] out = ForwardKinematics.positionsOfAllFrames(reach.output());
        double[] transfer = ForwardKinematics.positionsOfAllFrames(reach.transfer());
        int n = s.vertexCount();
        double worst = 0;
        for (int i = 0; i < out.length; i++) {
            if (!arms[(i / 3) % n]) {
                worst = Math.max(worst, Math.abs(out[i] - transfer[i]));
            }
        }
        assertTrue(worst <= 1e-9 * s.height(), "a leg or torso vertex moved by " + worst);
        assertTrue(largestDirectionDifference(reach.output(), reach.transfer(), arms) > 1e-3, "the arms were solved");
        assertTrue(largestDirectionDifference(reach.output(), reach.transfer(), not(arms)) <= 1e-9);
    }

    @Test
    void aUniformScaleHoldsEveryJointAtTheTransfer() {
        Motion m = SharedBvhData.motion("cmu/05_20.bvh").frames(0, 100);
        DgpRun run = run(m, DgpSettings.defaults(), RootTranslation.SCALE, "all=0.9");
        double[] a = run.transfer().values();
        double[] b = run.output().values();
        int c = m.skeleton().channelCount();
        for (int i = 0; i < a.length; i++) {
            assertEquals(a[i], b[i], 0.0, "frame " + i / c + " channel " + i % c);
        }
        DgpRun free = run(m, DgpSettings.defaults().withEditReach(false), RootTranslation.SCALE, "all=0.9");
        assertTrue(!Arrays.equals(free.transfer().values(), free.output().values()), "every joint free: a solve");
    }

    /**
     * The clip's floor ({@link ClipFloor}): a 30 fps clip whose arms edit the
     * inter-frame terms hold above the transfer's residual (measured 0.0147 against 0.0118) ends at
     * most at it; a clip already below is left bit for bit.
     */
    @Test
    void aClipAboveTheTransferIsFlooredAtItAndAClipBelowIsLeft() {
        Motion m = SharedBvhData.motion("other/misc/alpttex19_result_virtual_joints.bvh");
        RunSummary off = run(m, DgpSettings.defaults().withClipFloor(false), RootTranslation.COPY, "arms=1.2").summary();
        assertTrue(off.residual() > off.transferResidual(), off.toString());
        RunSummary on = run(m, DgpSettings.defaults(), RootTranslation.COPY, "arms=1.2").summary();
        assertTrue(on.residual() <= on.transferResidual(), on.toString());
        Motion below = SharedBvhData.motion("cmu/05_20.bvh").frames(0, 200);
        DgpRun a = run(below, DgpSettings.defaults(), RootTranslation.COPY, "shoulders=0.7");
        DgpRun b = run(below, DgpSettings.defaults().withClipFloor(false), RootTranslation.COPY, "shoulders=0.7");
        assertTrue(a.summary().residual() < a.summary().transferResidual());
        assertTrue(Arrays.equals(a.output().values(), b.output().values()));
    }
}
