package org.retarget.skeleton;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import org.apache.commons.geometry.euclidean.threed.Vector3D;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisAngleSequence;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisSequence;
import org.apache.commons.geometry.euclidean.threed.rotation.QuaternionRotation;
import org.junit.jupiter.api.Test;

/**
 * Forward kinematics against an independent implementation: Apache Commons Geometry's intrinsic
 * Euler sequences ({@code AxisAngleSequence.createRelative}) composed as quaternions, for all six
 * rotation orders, mixed orders along a chain, and the singular middle angle ±π/2; bone lengths
 * are preserved; position channels replace the OFFSET component.
 */
class ForwardKinematicsTest {
    private static final AxisSequence[] ORDERS = {AxisSequence.XYZ, AxisSequence.XZY, AxisSequence.YXZ,
        AxisSequence.YZX, AxisSequence.ZXY, AxisSequence.ZYX};
    private static final Channel[] ROTATIONS = {Channel.X_ROTATION, Channel.Y_ROTATION, Channel.Z_ROTATION};
    private static final Channel[] POSITIONS = {Channel.X_POSITION, Channel.Y_POSITION, Channel.Z_POSITION};

    /** One joint of a random chain: its rotation order, offset and three angles (radians). */
    record Link(AxisSequence order, double[] offset, double[] angles) {
    }

    private static List<Channel> rotationChannels(AxisSequence order) {
        List<Channel> channels = new ArrayList<>();
        for (char axis : order.name().toCharArray()) {
            channels.add(ROTATIONS[axis - 'X']);
        }
        return channels;
    }

    @Provide
    Arbitrary<List<Link>> chains() {
        return links().list().ofMinSize(1).ofMaxSize(7);
    }

    private Arbitrary<Link> links() {
        Arbitrary<Double> angle = Arbitraries.oneOf(
                Arbitraries.doubles().between(-6.28, 6.28).ofScale(6),
                Arbitraries.of(0.0, Math.PI / 2, -Math.PI / 2, Math.PI, -Math.PI));
        // the middle angle often exactly at the singularity (gimbal lock) of the sequence
        Arbitrary<Double> middle = Arbitraries.oneOf(angle, Arbitraries.of(Math.PI / 2, -Math.PI / 2));
        Arbitrary<Double> coordinate = Arbitraries.doubles().between(-50, 50).ofScale(4);
        return Combinators.combine(Arbitraries.of(ORDERS), coordinate.array(double[].class).ofSize(3),
                angle, middle, angle).as((order, offset, a, m, c) -> new Link(order, offset, new double[] {a, m, c}));
    }

    @Property(tries = 300)
    void chainWithMixedOrdersMatchesCommonsGeometry(@ForAll("chains") List<Link> chain,
            @ForAll @IntRange(min = -100, max = 100) int rootX) {
        Skeleton.Builder b = Skeleton.builder();
        List<Double> row = new ArrayList<>();
        for (int j = 0; j < chain.size(); j++) {
            Link link = chain.get(j);
            List<Channel> channels = rotationChannels(link.order());
            if (j == 0) {
                channels.add(0, Channel.X_POSITION);
                row.add((double) rootX);
            }
            b.addJoint("j" + j, j - 1, link.offset()[0], link.offset()[1], link.offset()[2], channels);
            for (double a : link.angles()) {
                row.add(a);
            }
        }
        b.addEndSite(chain.size() - 1, 0, 10, 0);
        Skeleton s = b.build();
        double[] values = row.stream().mapToDouble(Double::doubleValue).toArray();
        ForwardKinematics fk = new ForwardKinematics(s).compute(values);

        QuaternionRotation world = QuaternionRotation.identity();
        Vector3D position = Vector3D.ZERO;
        for (int j = 0; j < chain.size(); j++) {
            Link link = chain.get(j);
            Vector3D local = Vector3D.of(link.offset());
            if (j == 0) {
                local = Vector3D.of(rootX, link.offset()[1], link.offset()[2]);
            }
            position = position.add(world.apply(local));
            world = world.multiply(QuaternionRotation.fromAxisAngleSequence(AxisAngleSequence.createRelative(
                    link.order(), link.angles()[0], link.angles()[1], link.angles()[2])));
            assertVector(position, fk.positions(), j, 1e-9);
            for (int axis = 0; axis < 3; axis++) {
                Vector3D e = Vector3D.of(axis == 0 ? 1 : 0, axis == 1 ? 1 : 0, axis == 2 ? 1 : 0);
                Vector3D column = world.apply(e);
                double[] r = fk.rotations();
                assertEquals(column.getX(), r[9 * j + axis], 1e-12);
                assertEquals(column.getY(), r[9 * j + 3 + axis], 1e-12);
                assertEquals(column.getZ(), r[9 * j + 6 + axis], 1e-12);
            }
        }
        Vector3D tip = position.add(world.apply(Vector3D.of(0, 10, 0)));
        assertVector(tip, fk.positions(), chain.size(), 1e-9);
    }

    @Test
    void eachOfTheSixOrdersAtTheSingularMiddleAngle() {
        for (AxisSequence order : ORDERS) {
            for (double middle : new double[] {Math.PI / 2, -Math.PI / 2}) {
                Skeleton s = skeleton(b -> {
                    b.addJoint("a", -1, 0, 0, 0, rotationChannels(order));
                    b.addEndSite(0, 1, 2, 3);
                });
                double[] row = {0.3, middle, -1.1};
                double[] x = new ForwardKinematics(s).compute(row).positions();
                Vector3D expected = QuaternionRotation.fromAxisAngleSequence(
                        AxisAngleSequence.createRelative(order, 0.3, middle, -1.1)).apply(Vector3D.of(1, 2, 3));
                assertVector(expected, x, 1, 1e-12);
            }
        }
    }

    @Property(tries = 200)
    void boneLengthsArePreserved(@ForAll("chains") List<Link> chain) {
        Skeleton.Builder b = Skeleton.builder();
        double[] row = new double[3 * chain.size()];
        for (int j = 0; j < chain.size(); j++) {
            Link link = chain.get(j);
            // a branching tree: every other joint hangs from the root
            int parent = j == 0 ? -1 : (j % 2 == 0 ? 0 : j - 1);
            b.addJoint("j" + j, parent, link.offset()[0], link.offset()[1], link.offset()[2],
                    rotationChannels(link.order()));
            System.arraycopy(link.angles(), 0, row, 3 * j, 3);
        }
        Skeleton s = b.build();
        double[] x = new ForwardKinematics(s).compute(row).positions();
        for (int v = 1; v < s.vertexCount(); v++) {
            int p = s.parent(v);
            double d = Math.sqrt(square(x[3 * v] - x[3 * p]) + square(x[3 * v + 1] - x[3 * p + 1])
                    + square(x[3 * v + 2] - x[3 * p + 2]));
            assertEquals(s.boneLength(v), d, 1e-9 * (1 + s.boneLength(v)));
        }
    }

    @Test
    void positionChannelsReplaceTheOffsetComponent() {
        // a child with Xposition and Zposition only: its translation is (xpos, OFFSET y, zpos)
        Skeleton s = skeleton(b -> {
            b.addJoint("root", -1, 100, 200, 300, List.of(Channel.Y_POSITION));
            b.addJoint("child", 0, 1, 2, 3, List.of(Channel.X_POSITION, Channel.Z_POSITION, Channel.Z_ROTATION));
            b.addEndSite(1, 0, 1, 0);
        });
        double[] x = new ForwardKinematics(s).compute(new double[] {5, 7, 11, Math.PI / 2}).positions();
        assertArrayEquals(new double[] {100, 5, 300}, java.util.Arrays.copyOfRange(x, 0, 3));
        assertArrayEquals(new double[] {107, 7, 311}, java.util.Arrays.copyOfRange(x, 3, 6));
        // the End Site is turned by the child's Zrotation of 90°: (0, 1, 0) becomes (-1, 0, 0)
        assertArrayEquals(new double[] {106, 7, 311}, java.util.Arrays.copyOfRange(x, 6, 9), 1e-12);
    }

    @Test
    void positionsOfAllFramesStacksFrames() {
        Skeleton s = skeleton(b -> {
            b.addJoint("root", -1, 0, 0, 0, List.of(Channel.X_POSITION, Channel.Y_ROTATION));
            b.addEndSite(0, 0, 0, 2);
        });
        Motion m = Motion.ofOwned(s, 0.1, 2, new double[] {1, 0, 2, Math.PI / 2});
        double[] all = ForwardKinematics.positionsOfAllFrames(m);
        assertArrayEquals(new double[] {1, 0, 0, 1, 0, 2, 2, 0, 0, 4, 0, 0}, all, 1e-12);
    }

    private static Skeleton skeleton(java.util.function.Consumer<Skeleton.Builder> body) {
        Skeleton.Builder b = Skeleton.builder();
        body.accept(b);
        return b.build();
    }

    private static double square(double v) {
        return v * v;
    }

    private static void assertVector(Vector3D expected, double[] positions, int v, double tolerance) {
        double scale = 1 + expected.norm();
        assertEquals(expected.getX(), positions[3 * v], tolerance * scale, "x of vertex " + v);
        assertEquals(expected.getY(), positions[3 * v + 1], tolerance * scale, "y of vertex " + v);
        assertEquals(expected.getZ(), positions[3 * v + 2], tolerance * scale, "z of vertex " + v);
        assertTrue(Double.isFinite(positions[3 * v]));
    }
}
