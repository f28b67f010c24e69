package org.retarget.analysis.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.retarget.analysis.ContactOptions;
import org.retarget.bvh.BvhReader;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** Pictures of the demo clip: sizes, and pixels that differ exactly where the motions differ. */
class StickFigureRendererTest {
    static final int W = 300;
    static final int H = 420;
    /** A frame with the palms together in front of the chest. */
    static final int CLAP = 200;
    static Motion demo;
    static Motion shortShoulders;

    @BeforeAll
    static void read() {
        demo = BvhReader.read(Path.of("testdata/demo_contact.bvh")).motion();
        Skeleton s = demo.skeleton();
        double[] offsets = s.offsets();
        for (String clavicle : List.of("LeftArm", "RightArm")) {
            int v = s.indexOf(clavicle);
            for (int a = 0; a < 3; a++) {
                offsets[3 * v + a] *= 0.7;
            }
        }
        shortShoulders = demo.onSkeleton(s.withOffsets(offsets));
    }

    private static StickFigureRenderer renderer(Motion a, Motion b) {
        return StickFigureRenderer.of(List.of(new StickFigureRenderer.Panel("same label", a),
                new StickFigureRenderer.Panel("same label", b)), Camera.front(), W, H, ContactOptions.defaults(), CLAP, CLAP);
    }

    /** Whether pixel (x, y) carries ink (anything but the white background). */
    private static boolean ink(BufferedImage image, int x, int y) {
        return (image.getRGB(x, y) & 0xffffff) != 0xffffff;
    }

    /** Whether pixel (x, y) is well covered by a stroke of any panel colour (not a faint antialiased edge). */
    private static boolean strong(BufferedImage image, int x, int y) {
        int rgb = image.getRGB(x, y);
        return Math.min((rgb >> 16) & 0xff, Math.min((rgb >> 8) & 0xff, rgb & 0xff)) < 170;
    }

    /**
     * Pixels in rows {@code top..bottom} drawn firmly in one panel and not at all in the other (the
     * panels' colours differ, so faint antialiased edges are not compared; separator column excluded).
     */
    private static int differingPixels(BufferedImage image, int top, int bottom) {
        int count = 0;
        for (int y = Math.max(0, top); y <= Math.min(H - 1, bottom); y++) {
            for (int x = 2; x < W; x++) {
                boolean a = strong(image, x, y);
                boolean b = strong(image, W + x, y);
                if (a && !ink(image, W + x, y) || b && !ink(image, x, y)) {
                    count++;
                }
            }
        }
        return count;
    }

    private static int inkPixels(BufferedImage image, int panel, int top, int bottom) {
        int count = 0;
        for (int y = Math.max(0, top); y <= Math.min(H - 1, bottom); y++) {
            for (int x = 2; x < W; x++) {
                count += ink(image, panel * W + x, y) ? 1 : 0;
            }
        }
        return count;
    }

    @Test
    void imageHasOnePanelPerMotion() {
        BufferedImage image = renderer(demo, demo).render(CLAP);
        assertEquals(2 * W, image.getWidth());
        assertEquals(H, image.getHeight());
        StickFigureRenderer three = StickFigureRenderer.of(List.of(new StickFigureRenderer.Panel("a", demo),
                new StickFigureRenderer.Panel("b", demo), new StickFigureRenderer.Panel("c", demo)),
                Camera.front(), W, H, ContactOptions.defaults(), 0, demo.frameCount() - 1);
        assertEquals(3 * W, three.render(0).getWidth());
        assertEquals(0xffffff, three.render(0).getRGB(1, 1) & 0xffffff, "white background");
    }

    @Test
    void theSameMotionTwiceGivesTheSamePicture() {
        BufferedImage image = renderer(demo, demo).render(CLAP);
        assertEquals(0, differingPixels(image, 0, H - 1));
        assertTrue(inkPixels(image, 0, 0, H - 1) > 2000, "something is drawn");
    }

    @Test
    void shorterShouldersChangeTheArmsButNotTheLegs() {
        StickFigureRenderer r = renderer(demo, shortShoulders);
        BufferedImage image = r.render(CLAP);
        Skeleton s = demo.skeleton();
        int hipsRow = (int) Math.round(r.pixel(0, CLAP, s.indexOf("Hips"))[1]);
        int groundRow = (int) Math.round(r.groundRow());
        int shoulderRow = (int) Math.round(r.pixel(0, CLAP, s.indexOf("LeftArm"))[1]);
        int elbowRow = (int) Math.round(r.pixel(0, CLAP, s.indexOf("LeftForeArm"))[1]);
        assertEquals(r.pixel(0, CLAP, s.indexOf("LeftFoot"))[0], r.pixel(1, CLAP, s.indexOf("LeftFoot"))[0] - W, 1e-9);
        // legs: from below the hips to the ground line, the same pixels in both panels
        int legs = inkPixels(image, 0, hipsRow + 8, groundRow + 3);
        assertTrue(legs > 300, "legs drawn: " + legs);
        assertEquals(0, differingPixels(image, hipsRow + 8, groundRow + 3));
        // arms: between the shoulders and the elbows many pixels differ
        int arms = differingPixels(image, Math.min(shoulderRow, elbowRow) - 4, Math.max(shoulderRow, elbowRow) + 4);
        assertTrue(arms > 150, "differing arm pixels: " + arms);
    }

    @Test
    void contactsAreDrawnInRedInEveryPanel() {
        BufferedImage image = renderer(demo, shortShoulders).render(CLAP);
        int[] red = new int[2];
        for (int panel = 0; panel < 2; panel++) {
            for (int y = 40; y < H - 50; y++) {
                for (int x = 2; x < W; x++) {
                    int rgb = image.getRGB(panel * W + x, y);
                    int rr = (rgb >> 16) & 0xff;
                    int gg = (rgb >> 8) & 0xff;
                    int bb = rgb & 0xff;
                    red[panel] += rr > 180 && gg < 90 && bb < 90 ? 1 : 0;
                }
            }
        }
        assertTrue(red[0] > 20 && red[1] > 20, "red pixels " + red[0] + ", " + red[1]);
        BufferedImage rest = renderer(demo, shortShoulders).render(0);
        int restRed = 0;
        for (int y = 40; y < H - 50; y++) {
            for (int x = 2; x < 2 * W; x++) {
                int rgb = rest.getRGB(x, y);
                restRed += ((rgb >> 16) & 0xff) > 180 && ((rgb >> 8) & 0xff) < 90 && (rgb & 0xff) < 90 ? 1 : 0;
            }
        }
        assertEquals(0, restRed, "no contact in the rest pose");
        assertFalse(renderer(demo, demo).contacts().isEmpty());
    }
}
