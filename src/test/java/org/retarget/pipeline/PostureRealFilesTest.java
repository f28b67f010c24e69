package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/**
 * Issue 15 on real files: dgp never worse than the angle transfer when only the legs change. Short
 * clips of other rig families (14–46 frames), legs × 0.8 with the root translation scaled: the
 * residual at most the transfer's, and the torso (pelvis → neck) within 3° of the source's direction,
 * which the transfer keeps exactly.
 */
class PostureRealFilesTest {
    private static DgpRun legs(Motion m, DgpSettings settings) {
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("legs=0.8")));
        return DistanceRetargeting.of(settings, AngleTransfer.of(RootTranslation.SCALE, 1)).run(m, morphology, i -> { });
    }

    @ParameterizedTest
    @ValueSource(strings = {"other/lo-th/avatarlab_walk_daz6ch.bvh", "other/makehuman/mh_walk1.bvh",
        "other/accad/accad_Male1_C03_Run.bvh", "cmu/01_02_25frames.bvh", "other/misc/walk-cycle.bvh"})
    void shortClipsLegsEditResidualAtMostTransfers(String file) {
        Motion m = SharedBvhData.motion(file);
        RunSummary s = legs(m, DgpSettings.defaults()).summary();
        assertTrue(s.residual() <= s.transferResidual(), s.toString());
    }

    @Test
    void aShortWalkKeepsItsTorsoOnALegsEdit() {
        Motion m = SharedBvhData.motion("other/lo-th/avatarlab_walk_daz6ch.bvh");
        DgpRun run = legs(m, DgpSettings.defaults());
        double transfer = torsoDegrees(m, run.transfer());
        double dgp = torsoDegrees(m, run.output());
        assertEquals(0, transfer, 1e-6, "the transfer keeps every joint's world direction");
        assertTrue(dgp < 1e-6, "pelvis→neck " + dgp + "° from the source's: a legs edit does not reach the torso");
        // with every joint free (and no clip floor) the hand–foot pairs lean the torso back
        // without the posture terms (measured 6.9°), less with them
        DgpSettings everyJoint = DgpSettings.defaults().withEditReach(false).withClipFloor(false);
        double with = torsoDegrees(m, legs(m, everyJoint).output());
        double without = torsoDegrees(m, legs(m, everyJoint.withPostureWeight(0)).output());
        assertTrue(with < 3, "pelvis→neck " + with + "° from the source's");
        assertTrue(without > with + 2, "without posture terms " + without + "°, with " + with + "°");
    }

    @Test
    void aLongerCmuWalkKeepsItsTorsoAndResidual() {
        Motion m = SharedBvhData.motion("cmu/12_01.bvh").frames(0, 240);
        DgpRun run = legs(m, DgpSettings.defaults());
        assertTrue(torsoDegrees(m, run.output()) < 3, "pelvis→neck " + torsoDegrees(m, run.output()));
        assertTrue(run.summary().residual() < run.summary().transferResidual(), run.summary().toString());
    }

    @Test
    void theSmoothingDoesNotLiftAClipAboveTheTransfer() {
        // around frames 992–1005 of this clip the correction's rotation turns fast and the smoothed
        // poses fit no frame (residual 0.12–0.22 against the transfer's 0.015): without the floor of
        // TransferFloor the clip's residual is 0.0217 against the transfer's 0.0141
        Motion m = SharedBvhData.motion("other/misc/woosubwon_Coda03_center_root.bvh");
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=1.3")));
        DgpRun run = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1))
                .run(m, morphology, i -> { });
        assertTrue(run.summary().residual() <= run.summary().transferResidual(), run.summary().toString());
        for (int t = 990; t < 1010; t++) {
            assertTrue(run.frames().residual(t) < 0.05, "frame " + t + ": " + run.frames().residual(t));
        }
    }

    /** Mean over frames of the angle between pelvis → first neck joint in {@code source} and {@code out}. */
    static double torsoDegrees(Motion source, Motion out) {
        BodyMap body = BodyMap.of(source.skeleton());
        int a = body.pelvis();
        int b = body.neck().isEmpty() ? body.head() : body.neck().get(0);
        double[] xs = ForwardKinematics.positionsOfAllFrames(source);
        double[] xo = ForwardKinematics.positionsOfAllFrames(out);
        int n = source.skeleton().vertexCount();
        double sum = 0;
        for (int f = 0; f < source.frameCount(); f++) {
            int i = 3 * f * n;
            double dot = 0;
            double ns = 0;
            double no = 0;
            for (int c = 0; c < 3; c++) {
                double u = xs[i + 3 * b + c] - xs[i + 3 * a + c];
                double v = xo[i + 3 * b + c] - xo[i + 3 * a + c];
                dot += u * v;
                ns += u * u;
                no += v * v;
            }
            sum += Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, dot / Math.sqrt(ns * no)))));
        }
        return sum / source.frameCount();
    }
}
