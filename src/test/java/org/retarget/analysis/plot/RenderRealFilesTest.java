package org.retarget.analysis.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.analysis.ContactOptions;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Motion;

/** Every real file of cmu/ and other/ renders: a figure is drawn inside its panel. */
class RenderRealFilesTest {

    @Test
    void everyRealFileRendersItsMiddleFrame() throws IOException {
        List<Path> files = SharedBvhData.files("cmu", "other");
        assertTrue(files.size() > 80, files.size() + " files");
        for (Path f : files) {
            Motion m = BvhReader.read(f).motion();
            if (m.frameCount() == 0) {
                continue;
            }
            int t = m.frameCount() / 2;
            StickFigureRenderer r = StickFigureRenderer.of(List.of(new StickFigureRenderer.Panel(f.getFileName().toString(), m)),
                    Camera.front(), 160, 220, ContactOptions.defaults(), t, t);
            BufferedImage image = r.render(t);
            assertEquals(160, image.getWidth());
            int ink = 0;
            for (int y = 40; y < 220 - 50; y++) {
                for (int x = 0; x < 160; x++) {
                    ink += (image.getRGB(x, y) & 0xffffff) != 0xffffff ? 1 : 0;
                }
            }
            assertTrue(ink > 40, f + ": only " + ink + " pixels drawn");
            double[] root = r.pixel(0, t, 0);
            assertTrue(root[0] >= 0 && root[0] <= 160 && root[1] >= 0 && root[1] <= 220,
                    f + ": root drawn at " + root[0] + ", " + root[1]);
        }
    }
}
