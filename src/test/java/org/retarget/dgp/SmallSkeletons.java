package org.retarget.dgp;

import java.nio.file.Path;
import java.util.List;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** Hand-made skeletons and access to the shared real files for the dgp tests. */
public final class SmallSkeletons {
    private static final List<Channel> ROOT = List.of(Channel.X_POSITION, Channel.Y_POSITION, Channel.Z_POSITION,
            Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);
    private static final List<Channel> ZXY = List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);

    private SmallSkeletons() {
    }

    /**
     * A small body: 0 root; 1 spine (0,2,0); 2 head (0,1,0); 3 head end (0,0.5,0); 4 left arm (1,0,0)
     * under the spine; 5 left hand end (1,0,0); 6 right arm (−1,0,0) under the spine; 7 right hand
     * end (−1.5,0,0); 8 a zero-length joint under the root; 9 leg under it (0,−2,0); 10 foot end
     * (0,−1,0).
     */
    public static Skeleton body() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("Hips", -1, 0, 0, 0, ROOT);
        int spine = b.addJoint("Spine", root, 0, 2, 0, ZXY);
        int head = b.addJoint("Head", spine, 0, 1, 0, ZXY);
        b.addEndSite(head, 0, 0.5, 0);
        int left = b.addJoint("LeftArm", spine, 1, 0, 0, ZXY);
        b.addEndSite(left, 1, 0, 0);
        int right = b.addJoint("RightArm", spine, -1, 0, 0, ZXY);
        b.addEndSite(right, -1.5, 0, 0);
        int hip = b.addJoint("LHipJoint", root, 0, 0, 0, ZXY);
        int leg = b.addJoint("LeftLeg", hip, 0, -2, 0, ZXY);
        b.addEndSite(leg, 0, -1, 0);
        return b.build();
    }

    /** A real shared file, or the test is skipped with a message when the data folder is absent. */
    public static Motion real(String relative) {
        Path p = SharedBvhData.file(relative);
        return BvhReader.read(p).motion();
    }

    /** {@code skeleton} with every OFFSET except the roots' multiplied by {@code factor}. */
    public static Skeleton scaled(Skeleton skeleton, double factor) {
        double[] o = skeleton.offsets();
        for (int v = 0; v < skeleton.vertexCount(); v++) {
            if (skeleton.parent(v) >= 0) {
                for (int a = 0; a < 3; a++) {
                    o[3 * v + a] *= factor;
                }
            }
        }
        return skeleton.withOffsets(o);
    }
}
