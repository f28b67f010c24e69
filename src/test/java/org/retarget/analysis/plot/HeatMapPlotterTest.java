package org.retarget.analysis.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.analysis.AngleHistogram;
import org.retarget.analysis.JointStatistics;

class HeatMapPlotterTest {

    static JointStatistics joint() {
        // a blob around ζ = 90°, ω = 180° and a lone sample at ζ = 10°, ω = 20°
        int[] bins = new int[1001];
        int k = 0;
        for (int i = 0; i < 1000; i++) {
            double z = 90 + 20 * Math.sin(i * 0.37);
            double w = 180 + 40 * Math.cos(i * 0.91);
            bins[k++] = AngleHistogram.binOf(2, Math.toRadians(z), Math.toRadians(w));
        }
        bins[k++] = AngleHistogram.binOf(2, Math.toRadians(10), Math.toRadians(20));
        return new JointStatistics("LeftHand", "LeftForeArm", 1, List.of(AngleHistogram.ofBins(2, bins, k)));
    }

    @Test
    void aHeatMapHasItsSizeAndColoursWhereTheSamplesAre(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("LeftHand.png");
        HeatMapPlotter.withNote("test").writePng(joint(), png);
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(HeatMapPlotter.WIDTH, image.getWidth());
        assertEquals(HeatMapPlotter.HEIGHT, image.getHeight());
        Set<Integer> colours = new HashSet<>();
        for (int y = 0; y < image.getHeight(); y += 2) {
            for (int x = 0; x < image.getWidth(); x += 2) {
                colours.add(image.getRGB(x, y));
            }
        }
        assertTrue(colours.size() > 20, "only " + colours.size() + " colours");
        // the plot's middle (ω ≈ 180°, ζ ≈ 90°) is coloured, its lower right corner (ω ≈ 330°,
        // ζ ≈ 20°, never visited) is white: find the plot area from the white background
        int white = 0xFFFFFFFF;
        int cx = image.getWidth() * 45 / 100;
        int cy = image.getHeight() * 50 / 100;
        boolean colouredNearCentre = false;
        for (int dy = -15; dy <= 15 && !colouredNearCentre; dy++) {
            for (int dx = -15; dx <= 15; dx++) {
                int rgb = image.getRGB(cx + dx, cy + dy);
                int r = (rgb >> 16) & 255;
                int g = (rgb >> 8) & 255;
                int b = rgb & 255;
                if (Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b)) > 60) {
                    colouredNearCentre = true;
                    break;
                }
            }
        }
        assertTrue(colouredNearCentre, "no colour near the centre of the plot");
        assertEquals(white, image.getRGB(image.getWidth() * 78 / 100, image.getHeight() * 75 / 100));
    }

    @Test
    void aFigureHasAPanelPerPart(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("overview-Head-Hand-Leg-Foot.png");
        HeatMapPlotter.withNote("test").writeFigure(List.of(new HeatMapPlotter.Panel("Hand", Optional.of(joint())),
                new HeatMapPlotter.Panel("Head", Optional.empty()), new HeatMapPlotter.Panel("Leg", Optional.of(joint())),
                new HeatMapPlotter.Panel("Foot", Optional.of(joint()))), 2, png);
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(2 * HeatMapPlotter.WIDTH, image.getWidth());
        assertEquals(2 * HeatMapPlotter.HEIGHT, image.getHeight());
        // the same joint drawn twice gives the same pixels; the empty panel differs
        int w = HeatMapPlotter.WIDTH;
        int h = HeatMapPlotter.HEIGHT;
        int differentEmpty = 0;
        for (int y = 0; y < h; y += 3) {
            for (int x = 0; x < w; x += 3) {
                if (y > 60) { // below the titles, which name the parts
                    assertEquals(image.getRGB(x, h + y), image.getRGB(w + x, h + y));
                }
                if (image.getRGB(x, y) != image.getRGB(w + x, y)) {
                    differentEmpty++;
                }
            }
        }
        assertTrue(differentEmpty > 1000, "the empty panel looks like a full one");
    }

    @Test
    void theColourScaleRunsFromCoolToWarm() {
        java.awt.Color cool = LogPaintScale.colour(0);
        java.awt.Color warm = LogPaintScale.colour(1);
        assertTrue(cool.getBlue() > cool.getRed());
        assertTrue(warm.getRed() > warm.getBlue());
        LogPaintScale scale = new LogPaintScale(1000);
        assertEquals(cool, scale.getPaint(1));
        assertEquals(warm, scale.getPaint(1000));
    }
}
