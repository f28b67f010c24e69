package org.retarget.demo;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.retarget.analysis.ContactOptions;
import org.retarget.analysis.ContactPart;
import org.retarget.analysis.ContactSpan;
import org.retarget.analysis.Contacts;
import org.retarget.analysis.PairDistance;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhReader;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** The shipped demo clip is what the generator makes, and it has the contacts it promises. */
class DemoClipTest {
    static final Path CLIP = Path.of("testdata/demo_contact.bvh");
    static BvhFile file;
    static Motion motion;
    static List<ContactSpan> spans;

    @BeforeAll
    static void read() {
        file = BvhReader.read(CLIP);
        motion = file.motion();
        spans = Contacts.detect(motion, ContactOptions.defaults().withThresholdFraction(0.02));
    }

    @Test
    void fileIsSmallReadsCleanAndIsWhatTheGeneratorMakes() throws IOException {
        assertTrue(Files.size(CLIP) < 1_000_000, "size " + Files.size(CLIP));
        assertTrue(file.warnings().isEmpty(), file.warnings().toString());
        assertEquals(1.0 / 120, motion.frameTimeSeconds(), 1e-12);
        double seconds = (motion.frameCount() - 1) * motion.frameTimeSeconds();
        assertTrue(seconds >= 4 && seconds <= 6, seconds + " s");
        assertEquals(Files.readString(CLIP, StandardCharsets.UTF_8), DemoClipGenerator.bvhText(),
                "testdata/demo_contact.bvh differs from what scripts/make-demo writes");
        Skeleton s = motion.skeleton();
        assertEquals(38, s.vertexCount());
        assertEquals(29.5, s.height(), 1e-9);
        for (String name : List.of("Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "LowerBack",
                "Spine", "Spine1", "Neck", "Neck1", "Head", "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
                "LeftFingerBase", "LeftHandIndex1", "LThumb", "RThumb", "RightHandIndex1_End", "Head_End")) {
            assertTrue(s.contains(name), name);
        }
    }

    @Test
    void handsTouchEachOtherForOverASecond() {
        ContactSpan c = longest(ContactPart.HAND, ContactPart.HAND);
        assertTrue(c.frameCount() >= 120, c.toString());
        assertTrue(c.minDistance() < 0.02 * motion.skeleton().height(), c.toString());
        // the wrists meet in front of the chest: at the span's middle frame
        assertTrue(c.firstFrame() <= 200 && 200 <= c.lastFrame(), c.toString());
    }

    @Test
    void bothHandsTouchTheHead() {
        Skeleton s = motion.skeleton();
        ContactPart[] parts = Contacts.parts(s);
        for (String side : List.of("Left", "Right")) {
            ContactSpan c = spans.stream()
                    .filter(x -> parts[x.vertexA()] == ContactPart.HEAD && x.nameB().startsWith(side)
                            && parts[x.vertexB()] == ContactPart.HAND)
                    .max((x, y) -> Integer.compare(x.frameCount(), y.frameCount())).orElseThrow();
            assertTrue(c.frameCount() >= 60, c.toString());
        }
    }

    /** The point of the clip: shorter clavicles with plain angle transfer break both contacts. */
    @Test
    void angleTransferWithShorterShouldersBreaksTheContacts() {
        Skeleton s = motion.skeleton();
        double[] offsets = s.offsets();
        for (String clavicle : List.of("LeftArm", "RightArm")) {
            int v = s.indexOf(clavicle);
            for (int a = 0; a < 3; a++) {
                offsets[3 * v + a] *= 0.7;
            }
        }
        Motion transfer = motion.onSkeleton(s.withOffsets(offsets));
        double limit = 0.02 * s.height();
        PairDistance hands = Contacts.measure(longest(ContactPart.HAND, ContactPart.HAND), transfer);
        assertTrue(hands.min() > 2 * limit, hands.toString());
        PairDistance head = Contacts.measure(longest(ContactPart.HEAD, ContactPart.HAND), transfer);
        assertTrue(head.min() > limit, head.toString());
    }

    /** Episodes: one per pair of part instances and overlapping frames — hands together, each hand on the head. */
    @Test
    void episodesGroupThePairsOfOneContact() {
        Skeleton s = motion.skeleton();
        ContactPart[] parts = Contacts.parts(s);
        List<ContactSpan> episodes = Contacts.episodes(spans, s);
        long handHand = episodes.stream().filter(e -> parts[e.vertexA()] == ContactPart.HAND
                && parts[e.vertexB()] == ContactPart.HAND && e.frameCount() >= 120).count();
        long headHand = episodes.stream().filter(e -> parts[e.vertexA()] == ContactPart.HEAD
                && parts[e.vertexB()] == ContactPart.HAND).count();
        assertEquals(1, handHand, episodes.toString());
        assertEquals(2, headHand, episodes.toString());
        assertTrue(episodes.size() < spans.size());
        int[] keys = Contacts.keyFrames(episodes);
        for (ContactSpan e : episodes) {
            assertTrue(java.util.Arrays.stream(keys).anyMatch(k -> k == e.minFrame()), e.toString());
        }
    }

    private static ContactSpan longest(ContactPart a, ContactPart b) {
        ContactPart[] parts = Contacts.parts(motion.skeleton());
        return spans.stream().filter(x -> parts[x.vertexA()] == a && parts[x.vertexB()] == b)
                .max((x, y) -> Integer.compare(x.frameCount(), y.frameCount())).orElseThrow();
    }
}
