package org.retarget.analysis.plot;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import org.junit.jupiter.api.Test;

class AnimatedGifTest {
    private static BufferedImage frame(int k) {
        BufferedImage image = new BufferedImage(120, 80, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, 120, 80);
        g.setColor(Color.BLUE);
        g.fillRect(5, 5, 10, 70);
        g.setColor(Color.RED);
        g.fillRect(20 + 7 * k, 30, 12, 12);
        g.dispose();
        return image;
    }

    @Test
    void noTemporaryCacheFileIsUsedWhileWriting(@org.junit.jupiter.api.io.TempDir java.nio.file.Path cache)
            throws IOException {
        java.io.File before = ImageIO.getCacheDirectory();
        boolean useCache = ImageIO.getUseCache();
        try {
            ImageIO.setUseCache(true);
            ImageIO.setCacheDirectory(cache.toFile());
            try (AnimatedGif gif = AnimatedGif.start(new ByteArrayOutputStream(), 4)) {
                gif.add(frame(0));
                try (java.util.stream.Stream<java.nio.file.Path> files = java.nio.file.Files.list(cache)) {
                    assertEquals(List.of(), files.toList());
                }
            }
        } finally {
            ImageIO.setCacheDirectory(before);
            ImageIO.setUseCache(useCache);
        }
    }

    /** Stored frames are the changed rectangles; put back together they give every frame exactly. */
    @Test
    void changedRectanglesRebuildEveryFrame() throws IOException {
        List<BufferedImage> frames = new ArrayList<>();
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (AnimatedGif gif = AnimatedGif.start(bytes, 4)) {
            for (int k = 0; k < 6; k++) {
                frames.add(frame(k));
                gif.add(frames.get(k));
            }
            gif.add(frame(5)); // unchanged: a 1 × 1 update
        }
        try (ImageInputStream in = ImageIO.createImageInputStream(new ByteArrayInputStream(bytes.toByteArray()))) {
            ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
            reader.setInput(in);
            assertEquals(7, reader.getNumImages(true));
            BufferedImage canvas = new BufferedImage(120, 80, BufferedImage.TYPE_INT_RGB);
            for (int k = 0; k < 7; k++) {
                BufferedImage part = reader.read(k);
                IIOMetadataNode root = (IIOMetadataNode) reader.getImageMetadata(k).getAsTree("javax_imageio_gif_image_1.0");
                IIOMetadataNode d = (IIOMetadataNode) root.getElementsByTagName("ImageDescriptor").item(0);
                int x = Integer.parseInt(d.getAttribute("imageLeftPosition"));
                int y = Integer.parseInt(d.getAttribute("imageTopPosition"));
                if (k > 0) {
                    assertTrue(part.getWidth() * part.getHeight() < 120 * 80 / 3, "frame " + k + " stores only the change");
                }
                Graphics2D g = canvas.createGraphics();
                g.drawImage(part, x, y, null);
                g.dispose();
                BufferedImage expected = frames.get(Math.min(k, 5));
                assertArrayEquals(expected.getRGB(0, 0, 120, 80, null, 0, 120), canvas.getRGB(0, 0, 120, 80, null, 0, 120),
                        "frame " + k);
            }
            reader.dispose();
        }
        assertEquals(1, AnimatedGif.delayForFps(120));
        assertEquals(4, AnimatedGif.delayForFps(25));
    }
}
