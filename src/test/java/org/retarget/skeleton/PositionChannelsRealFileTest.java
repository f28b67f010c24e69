package org.retarget.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;

/**
 * The position-channel decision on a real file with 6 channels on every joint (a Daz export):
 * its joints' position channels repeat their OFFSETs, so reading them as a REPLACEMENT of the
 * OFFSET keeps every bone at its OFFSET length on every frame, where ADDING them (three.js,
 * fairmotion) would double every bone.
 */
class PositionChannelsRealFileTest {

    @Test
    void positionChannelsReplaceOffsetsOnEveryJoint() {
        Motion m = BvhReader.read(SharedBvhData.file("other/lo-th/avatarlab_walk_daz6ch.bvh")).motion();
        Skeleton s = m.skeleton();
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] row = new double[s.channelCount()];
        int checked = 0;
        for (int t = 0; t < m.frameCount(); t++) {
            double[] x = fk.compute(m.copyFrame(t, row)).positions();
            for (int v = 0; v < s.vertexCount(); v++) {
                int p = s.parent(v);
                if (p < 0 || s.channelCount(v) != 6) {
                    continue;
                }
                double[] translation = new double[3];
                for (int k = 0; k < 6; k++) {
                    Channel c = s.channel(v, k);
                    if (!c.isRotation()) {
                        translation[c.axis()] = row[s.channelStart(v) + k];
                        // the premise: this exporter writes the OFFSET again as position channels
                        assertEquals(s.offset(v, c.axis()), translation[c.axis()], 1e-9, s.name(v));
                    }
                }
                double bone = Math.sqrt(sq(x[3 * v] - x[3 * p]) + sq(x[3 * v + 1] - x[3 * p + 1])
                        + sq(x[3 * v + 2] - x[3 * p + 2]));
                assertEquals(s.boneLength(v), bone, 1e-9 * (1 + bone), s.name(v) + " frame " + t);
                checked++;
            }
        }
        assertTrue(checked > 1000, "checked " + checked + " bones");
    }

    private static double sq(double v) {
        return v * v;
    }
}
