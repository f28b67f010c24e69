package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RenderCommandTest {
    static final String DEMO = "testdata/demo_contact.bvh";

    @TempDir
    Path dir;

    @Test
    void writesAPngOfTheRequestedSize() throws IOException {
        Path out = dir.resolve("pose.png");
        CommandRun run = CommandRun.of("render", DEMO, DEMO, "--time", "1.5", "--size", "200x300",
                "--labels", "a,b", "-o", out.toString());
        assertEquals(0, run.exitCode(), run.err());
        BufferedImage image = ImageIO.read(out.toFile());
        assertEquals(400, image.getWidth());
        assertEquals(300, image.getHeight());
        assertEquals("retarget: wrote " + out + " (frame 180, 400 x 300)\n", run.err());
    }

    @Test
    void gifHasOneImagePerSampledFrameAndLoops() throws IOException {
        Path out = dir.resolve("clip.gif");
        // 120 fps sampled at 30 fps: every 4th frame of 0..60, 16 images, 3/100 s each
        CommandRun run = CommandRun.of("render", DEMO, "--gif", out.toString(), "--from", "0", "--to", "0.5s",
                "--fps", "30", "--size", "160x200");
        assertEquals(0, run.exitCode(), run.err());
        try (ImageInputStream in = ImageIO.createImageInputStream(out.toFile())) {
            ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
            reader.setInput(in);
            assertEquals(16, reader.getNumImages(true));
            assertEquals(160, reader.getWidth(0));
            IIOMetadataNode root = (IIOMetadataNode) reader.getImageMetadata(0).getAsTree("javax_imageio_gif_image_1.0");
            IIOMetadataNode control = (IIOMetadataNode) root.getElementsByTagName("GraphicControlExtension").item(0);
            assertEquals("3", control.getAttribute("delayTime"));
            IIOMetadataNode app = (IIOMetadataNode) root.getElementsByTagName("ApplicationExtension").item(0);
            assertEquals("NETSCAPE", app.getAttribute("applicationID"));
            byte[] loop = (byte[]) app.getUserObject();
            assertEquals(0, loop[1] | loop[2], "loop count 0: forever");
            reader.dispose();
        }
    }

    @Test
    void keyFramesOfTheDemoAreItsContacts() throws IOException {
        Path base = dir.resolve("keys").resolve("demo.png");
        CommandRun run = CommandRun.of("render", DEMO, "--key-frames", "--size", "160x200", "-o", base.toString());
        assertEquals(0, run.exitCode(), run.err());
        List<String> names;
        try (Stream<Path> files = Files.list(base.getParent())) {
            names = files.map(p -> p.getFileName().toString()).sorted().toList();
        }
        assertTrue(names.size() >= 2, names.toString());
        // one key frame in the hand-to-hand phase (0.8–2.5 s), one with the hands on the head (3.0–4.0 s)
        List<Integer> frames = names.stream().map(n -> Integer.parseInt(n.substring(6, 10))).toList();
        assertTrue(frames.stream().anyMatch(f -> f >= 96 && f <= 300), names.toString());
        assertTrue(frames.stream().anyMatch(f -> f >= 360 && f <= 480), names.toString());
        for (String n : names) {
            assertTrue(n.matches("demo_f\\d{4}\\.png"), n);
        }
    }

    @Test
    void badArgumentsAreUsageErrors() {
        CommandRun labels = CommandRun.of("render", DEMO, "--labels", "a,b", "--frame", "3", "-o",
                dir.resolve("x.png").toString());
        assertEquals(2, labels.exitCode());
        assertEquals("retarget: --labels has 2 names for 1 input files\n", labels.err());
        CommandRun frame = CommandRun.of("render", DEMO, "--frame", "601", "-o", dir.resolve("x.png").toString());
        assertEquals(2, frame.exitCode());
        assertEquals("retarget: --frame 601 is frame 601, outside the frames 0..600 that every input has\n", frame.err());
        CommandRun nothing = CommandRun.of("render", DEMO, "--frame", "3");
        assertEquals(2, nothing.exitCode());
        CommandRun both = CommandRun.of("render", DEMO, "--frame", "3", "--time", "1", "-o", dir.resolve("x.png").toString());
        assertEquals("retarget: --frame and --time both given; choose one\n", both.err());
        CommandRun view = CommandRun.of("render", DEMO, "--frame", "3", "--view", "sideways", "-o",
                dir.resolve("x.png").toString());
        assertEquals(2, view.exitCode());
        assertTrue(view.err().startsWith("retarget: --view: ") && view.err().contains("sideways"), view.err());
        CommandRun up = CommandRun.of("render", DEMO, "--frame", "3", "--up", "x", "-o", dir.resolve("x.png").toString());
        assertEquals(2, up.exitCode());
        assertEquals("retarget: Invalid value for option '--up-axis': expected y or z, was 'x'\n", up.err());
        CommandRun upAxis = CommandRun.of("render", DEMO, "--frame", "3", "--up-axis", "x", "-o",
                dir.resolve("x.png").toString());
        assertEquals(up, upAxis);
        Path gif = dir.resolve("x.gif");
        CommandRun pngAsGif = CommandRun.of("render", DEMO, "--frame", "3", "-o", gif.toString());
        assertEquals(new CommandRun(2, "", "retarget: -o " + gif + " writes PNG pictures; for an animation use --gif "
                + gif + "\n"), pngAsGif);
        assertFalse(Files.exists(gif));
    }

    @Test
    void keyFrameNames() {
        assertEquals(Path.of("out/a_f0042.png"), RenderCommand.keyFramePath(Path.of("out/a.png"), 42));
        assertEquals(Path.of("a_f12345"), RenderCommand.keyFramePath(Path.of("a"), 12345).resolveSibling("a_f12345"));
    }
}
