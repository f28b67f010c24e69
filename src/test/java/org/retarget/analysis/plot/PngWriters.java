package org.retarget.analysis.plot;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;

/** The project's PNG writer for benchmarks outside its package. */
public final class PngWriters {
    private PngWriters() {
    }

    public static void project(BufferedImage image, OutputStream out) throws IOException {
        PngEncoder.write(image, out);
    }
}
