package org.retarget.analysis.plot;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.util.Iterator;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOInvalidTreeException;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageOutputStream;
import javax.imageio.stream.MemoryCacheImageOutputStream;

/**
 * Writes an animated GIF with {@code javax.imageio}'s GIF writer: every frame shown for the same
 * delay, looping forever (the NETSCAPE2.0 application extension with loop count 0). The writer
 * builds a palette of at most 256 colours per frame. After the first frame only the rectangle that
 * changed is stored (placed by the image descriptor's offsets, earlier pixels left in place), which
 * keeps previews of mostly still figures small.
 */
public final class AnimatedGif implements AutoCloseable {
    private static final String FORMAT = "javax_imageio_gif_image_1.0";

    private final ImageWriter writer;
    private final ImageOutputStream stream;
    private final int delayCentiseconds;
    private boolean first = true;
    private BufferedImage previous;

    private AnimatedGif(ImageWriter writer, ImageOutputStream stream, int delayCentiseconds) {
        this.writer = writer;
        this.stream = stream;
        this.delayCentiseconds = delayCentiseconds;
    }

    /**
     * Starts a GIF on {@code out} (closed by {@link #close()} only as far as the image stream goes;
     * the caller closes {@code out}).
     *
     * @param delayCentiseconds how long each frame shows, in hundredths of a second (GIF's unit)
     */
    public static AnimatedGif start(OutputStream out, int delayCentiseconds) throws IOException {
        if (delayCentiseconds < 1) {
            throw new IllegalArgumentException("frame delay must be >= 1 centisecond, was " + delayCentiseconds);
        }
        Iterator<ImageWriter> writers = ImageIO.getImageWritersByFormatName("gif");
        if (!writers.hasNext()) {
            throw new IOException("this Java runtime has no GIF writer");
        }
        ImageWriter writer = writers.next();
        // in memory, not ImageIO's default file cache (a temporary file in java.io.tmpdir per GIF)
        ImageOutputStream stream = new MemoryCacheImageOutputStream(out);
        writer.setOutput(stream);
        writer.prepareWriteSequence(null);
        return new AnimatedGif(writer, stream, delayCentiseconds);
    }

    /** The GIF delay for a frame rate: {@code round(100 / fps)} centiseconds, at least 1. */
    public static int delayForFps(double fps) {
        return (int) Math.max(1, Math.round(100 / fps));
    }

    /** Appends one frame; every frame must have the size of the first. */
    public void add(BufferedImage image) throws IOException {
        int[] box = {0, 0, image.getWidth(), image.getHeight()};
        if (previous != null) {
            if (previous.getWidth() != image.getWidth() || previous.getHeight() != image.getHeight()) {
                throw new IllegalArgumentException("frame of " + image.getWidth() + " x " + image.getHeight()
                        + " after frames of " + previous.getWidth() + " x " + previous.getHeight());
            }
            box = changed(previous, image);
        }
        BufferedImage part = box[2] == image.getWidth() && box[3] == image.getHeight() ? image
                : image.getSubimage(box[0], box[1], box[2], box[3]);
        previous = image;
        ImageWriteParam param = writer.getDefaultWriteParam();
        IIOMetadata metadata = writer.getDefaultImageMetadata(ImageTypeSpecifier.createFromRenderedImage(part), param);
        IIOMetadataNode root = (IIOMetadataNode) metadata.getAsTree(FORMAT);
        IIOMetadataNode descriptor = child(root, "ImageDescriptor");
        descriptor.setAttribute("imageLeftPosition", Integer.toString(box[0]));
        descriptor.setAttribute("imageTopPosition", Integer.toString(box[1]));
        descriptor.setAttribute("imageWidth", Integer.toString(box[2]));
        descriptor.setAttribute("imageHeight", Integer.toString(box[3]));
        descriptor.setAttribute("interlaceFlag", "FALSE");
        IIOMetadataNode control = child(root, "GraphicControlExtension");
        control.setAttribute("disposalMethod", "doNotDispose");
        control.setAttribute("userInputFlag", "FALSE");
        control.setAttribute("transparentColorFlag", "FALSE");
        control.setAttribute("delayTime", Integer.toString(delayCentiseconds));
        control.setAttribute("transparentColorIndex", "0");
        if (first) {
            IIOMetadataNode extensions = child(root, "ApplicationExtensions");
            IIOMetadataNode loop = new IIOMetadataNode("ApplicationExtension");
            loop.setAttribute("applicationID", "NETSCAPE");
            loop.setAttribute("authenticationCode", "2.0");
            loop.setUserObject(new byte[] {1, 0, 0});
            extensions.appendChild(loop);
            first = false;
        }
        try {
            metadata.setFromTree(FORMAT, root);
        } catch (IIOInvalidTreeException e) {
            throw new IOException("GIF metadata rejected: " + e.getMessage(), e);
        }
        writer.writeToSequence(new IIOImage(part, null, metadata), param);
    }

    /** The smallest rectangle {x, y, width, height} holding every pixel that differs (at least 1 × 1). */
    static int[] changed(BufferedImage a, BufferedImage b) {
        int w = a.getWidth();
        int h = a.getHeight();
        int minX = w;
        int minY = h;
        int maxX = -1;
        int maxY = -1;
        int[] rowA = new int[w];
        int[] rowB = new int[w];
        for (int y = 0; y < h; y++) {
            a.getRGB(0, y, w, 1, rowA, 0, w);
            b.getRGB(0, y, w, 1, rowB, 0, w);
            for (int x = 0; x < w; x++) {
                if (rowA[x] != rowB[x]) {
                    minX = Math.min(minX, x);
                    maxX = Math.max(maxX, x);
                    minY = Math.min(minY, y);
                    maxY = y;
                }
            }
        }
        if (maxX < 0) {
            return new int[] {0, 0, 1, 1};
        }
        return new int[] {minX, minY, maxX - minX + 1, maxY - minY + 1};
    }

    @Override
    public void close() throws IOException {
        try {
            writer.endWriteSequence();
            stream.flush();
        } finally {
            writer.dispose();
            stream.close();
        }
    }

    private static IIOMetadataNode child(IIOMetadataNode root, String name) {
        for (int i = 0; i < root.getLength(); i++) {
            if (root.item(i).getNodeName().equalsIgnoreCase(name)) {
                return (IIOMetadataNode) root.item(i);
            }
        }
        IIOMetadataNode node = new IIOMetadataNode(name);
        root.appendChild(node);
        return node;
    }
}
