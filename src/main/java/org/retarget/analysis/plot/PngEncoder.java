package org.retarget.analysis.plot;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;

/**
 * A small PNG writer for opaque charts: 8-bit RGB, every scanline with the "Sub" filter, one zlib
 * stream at a fast compression level: faster than {@code ImageIO}'s writer on the heat maps of
 * {@code retarget stats}, for somewhat larger files ({@code scripts/bench PngEncoder}); any PNG
 * reader reads it.
 */
final class PngEncoder {
    private static final byte[] SIGNATURE = {(byte) 137, 80, 78, 71, 13, 10, 26, 10};

    private PngEncoder() {
    }

    /** Writes {@code image} (alpha ignored) as PNG. */
    static void write(BufferedImage image, OutputStream out) throws IOException {
        int w = image.getWidth();
        int h = image.getHeight();
        DataOutputStream data = new DataOutputStream(out);
        data.write(SIGNATURE);
        ByteArrayOutputStream header = new ByteArrayOutputStream(13);
        DataOutputStream hd = new DataOutputStream(header);
        hd.writeInt(w);
        hd.writeInt(h);
        hd.writeByte(8); // bit depth
        hd.writeByte(2); // colour type: RGB
        hd.writeByte(0); // deflate
        hd.writeByte(0); // adaptive filtering with five basic types
        hd.writeByte(0); // no interlace
        chunk(data, "IHDR", header.toByteArray());
        ByteArrayOutputStream compressed = new ByteArrayOutputStream(w * h / 4 + 1024);
        Deflater deflater = new Deflater(3);
        try (DeflaterOutputStream z = new DeflaterOutputStream(compressed, deflater, 1 << 16)) {
            int[] argb = new int[w];
            byte[] line = new byte[1 + 3 * w];
            line[0] = 1; // Sub: each byte minus the byte three to the left
            for (int y = 0; y < h; y++) {
                image.getRGB(0, y, w, 1, argb, 0, w);
                int pr = 0;
                int pg = 0;
                int pb = 0;
                for (int x = 0; x < w; x++) {
                    int r = (argb[x] >> 16) & 255;
                    int g = (argb[x] >> 8) & 255;
                    int b = argb[x] & 255;
                    line[1 + 3 * x] = (byte) (r - pr);
                    line[2 + 3 * x] = (byte) (g - pg);
                    line[3 + 3 * x] = (byte) (b - pb);
                    pr = r;
                    pg = g;
                    pb = b;
                }
                z.write(line);
            }
        } finally {
            deflater.end();
        }
        chunk(data, "IDAT", compressed.toByteArray());
        chunk(data, "IEND", new byte[0]);
        data.flush();
    }

    private static void chunk(DataOutputStream out, String type, byte[] body) throws IOException {
        byte[] t = type.getBytes(StandardCharsets.US_ASCII);
        out.writeInt(body.length);
        out.write(t);
        out.write(body);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(body);
        out.writeInt((int) crc.getValue());
    }
}
