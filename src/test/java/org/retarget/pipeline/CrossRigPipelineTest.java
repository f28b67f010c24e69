package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** What no pair pins keeps its rest pose; --steps across rigs; the character's hierarchy out. */
class CrossRigPipelineTest {

    private static Path file(String name) {
        Path p = SharedBvhData.file(name);
        return p;
    }

    @Test
    void jointsWithNothingMappedBelowKeepTheirRestPoseRelativeToTheirParent() {
        Motion clip = BvhReader.read(file("cmu/05_20.bvh")).motion().frames(0, 120);
        Skeleton rokoko = BvhReader.readSkeleton(file("other/rokoko/animdrawings_rokoko_jesse_dance.bvh"));
        Correspondence map = Correspondence.automatic(clip.skeleton(), rokoko);
        Morphology onto = Morphology.onto(map);
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        Motion base = transfer.transfer(clip, onto);
        Motion dgp = DistanceRetargeting.of(DgpSettings.defaults(), transfer).run(clip, onto, done -> { }).output();
        boolean[] below = new boolean[rokoko.vertexCount()];
        for (int v = 0; v < rokoko.vertexCount(); v++) {
            if (map.sourceOf(v) >= 0) {
                for (int p = rokoko.parent(v); p >= 0; p = rokoko.parent(p)) {
                    below[p] = true;
                }
            }
        }
        int free = 0;
        for (int v = 0; v < rokoko.vertexCount(); v++) {
            if (rokoko.isEndSite(v) || map.sourceOf(v) >= 0 || below[v]) {
                continue;
            }
            free++;
            for (int k = 0; k < rokoko.channelCount(v); k++) {
                if (!rokoko.channel(v, k).isRotation()) {
                    continue;
                }
                int c = rokoko.channelStart(v) + k;
                for (int t = 0; t < clip.frameCount(); t++) {
                    assertEquals(0, base.value(t, c), 1e-12, rokoko.name(v) + " in the transfer");
                    assertEquals(base.value(t, c), dgp.value(t, c), 1e-12, rokoko.name(v) + " in dgp");
                }
            }
        }
        // the Rokoko rig's fingers (index, ring, pinky, thumb chains) are unmapped from CMU's hand
        assertTrue(free >= 20, "unmapped leaf joints: " + free);
    }

    @Test
    void stagesAcrossRigsEndOnTheCharacter() {
        Motion clip = BvhReader.read(file("cmu/13_26_gzcommon.bvh")).motion().frames(0, 90);
        Skeleton lafan = BvhReader.readSkeleton(file("other/lafan1/bvhio_file1_lafan1.bvh"));
        Correspondence map = Correspondence.automatic(clip.skeleton(), lafan);
        DgpRun run = DistanceRetargeting.of(DgpSettings.defaults().withSteps(3), AngleTransfer.of(RootTranslation.COPY, 1))
                .run(clip, Morphology.onto(map), done -> { });
        assertEquals(3, run.summary().stages());
        assertTrue(Correspondence.sameTree(lafan, run.output().skeleton()));
        assertEquals(0, run.summary().maxBoneLengthError(), 1e-9 * lafan.height());
        assertTrue(Double.isFinite(run.summary().residual()) && run.summary().residual() < 0.2,
                "residual " + run.summary().residual());
        // the proportioned character has the character's tree and the clip's bone path lengths
        Skeleton proportioned = DistanceRetargeting.proportioned(map);
        assertTrue(Correspondence.sameTree(lafan, proportioned));
        int hips = lafan.indexOf("Hips");
        int foot = lafan.indexOf("LeftFoot");
        assertEquals(clip.skeleton().pathLengthDown(clip.skeleton().indexOf("Hips"), clip.skeleton().indexOf("LeftFoot")),
                proportioned.pathLengthDown(hips, foot), 1e-9 * clip.skeleton().height());
    }

    @Test
    void plantedFeetOfARigLyingAtPostureZeroAreItsFeet() {
        Motion lafan = BvhReader.read(file("other/lafan1/bvhio_file1_lafan1.bvh")).motion().frames(0, 60);
        Skeleton s = lafan.skeleton();
        PlantedFeet feet = PlantedFeet.of(lafan, 1);
        assertTrue(feet.count() > 0);
        for (int i = 0; i < feet.count(); i++) {
            String name = s.name(feet.vertex(i));
            assertTrue(name.contains("Foot") || name.contains("Toe"), name);
        }
    }

    @Test
    void aJointThatCannotTakeItsRotationLeavesItsChildrenPlacedAgainstWhatIsWritten() {
        Motion clip = BvhReader.read(file("cmu/12_01.bvh")).motion().frames(0, 30);
        Skeleton disguised = CrossRigInvarianceTest.disguise(clip.skeleton());
        // the disguised forearm keeps one rotation channel only
        Skeleton.Builder b = Skeleton.builder();
        for (int v = 0; v < disguised.vertexCount(); v++) {
            if (disguised.isEndSite(v)) {
                b.addEndSite(disguised.parent(v), disguised.offset(v, 0), disguised.offset(v, 1), disguised.offset(v, 2));
            } else {
                java.util.List<org.retarget.skeleton.Channel> ch = disguised.name(v).equals("DEF_ForeArm_l")
                        ? java.util.List.of(org.retarget.skeleton.Channel.fromBvhName("Zrotation")) : disguised.channels(v);
                b.addJoint(disguised.name(v), disguised.parent(v), disguised.offset(v, 0), disguised.offset(v, 1),
                        disguised.offset(v, 2), ch);
            }
        }
        Skeleton rig = b.build();
        Motion out = AngleTransfer.of(RootTranslation.COPY, 1).transfer(clip,
                Morphology.onto(Correspondence.automatic(clip.skeleton(), rig)));
        // the hand's bones below the forearm point where the clip's do
        int hand = clip.skeleton().indexOf("LeftHand");
        int finger = -1;
        for (int v = hand + 1; v < clip.skeleton().vertexCount(); v++) {
            // the vertex below the hand farthest from it
            boolean below = false;
            for (int p = clip.skeleton().parent(v); p >= 0; p = clip.skeleton().parent(p)) {
                below |= p == hand;
            }
            if (below && (finger < 0 || clip.skeleton().pathLengthDown(hand, v) > clip.skeleton().pathLengthDown(hand, finger))) {
                finger = v;
            }
        }
        double[] a = org.retarget.skeleton.ForwardKinematics.positionsOfAllFrames(clip);
        double[] x = org.retarget.skeleton.ForwardKinematics.positionsOfAllFrames(out);
        int n = clip.skeleton().vertexCount();
        for (int t = 0; t < clip.frameCount(); t++) {
            double[] u = new double[3];
            double[] w = new double[3];
            for (int k = 0; k < 3; k++) {
                u[k] = a[3 * (t * n + finger) + k] - a[3 * (t * n + hand) + k];
                w[k] = x[3 * (t * n + finger) + k] - x[3 * (t * n + hand) + k];
            }
            double cos = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2])
                    / Math.sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
            assertTrue(cos > 1 - 1e-9, "frame " + t + ": hand bone off by " + Math.toDegrees(Math.acos(Math.min(1, cos))) + "°");
        }
    }
}
