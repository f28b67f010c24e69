package org.retarget.files;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.Writer;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Writes a file through a temporary sibling that is moved into place only when the content is
 * complete, so a reader never sees a partial file and a failed run leaves the old file intact.
 */
public final class AtomicFile {

    /** Produces the content into a stream. */
    @FunctionalInterface
    public interface StreamContent {
        void writeTo(OutputStream out) throws IOException;
    }

    /** Produces the content as text. */
    @FunctionalInterface
    public interface TextContent {
        void writeTo(Writer out) throws IOException;
    }

    private AtomicFile() {
    }

    /**
     * Temporary files being written. A JVM that exits mid-write (Ctrl-C, SIGTERM, {@code System.exit}
     * from another thread) runs no {@code finally} of the writing threads, so a shutdown hook deletes
     * these instead of leaving {@code .NAME...tmp} files behind. (SIGKILL runs no hook.)
     */
    private static final class Pending {
        static final Set<Path> FILES = ConcurrentHashMap.newKeySet();

        static {
            Runtime.getRuntime().addShutdownHook(new Thread(Pending::deleteAll, "retarget-temporary-files"));
        }

        private static void deleteAll() {
            for (Path p : FILES) {
                try {
                    Files.deleteIfExists(p);
                } catch (IOException e) {
                    // exiting anyway: nothing better to do than leave it
                }
            }
        }
    }

    /** Writes UTF-8 text to {@code target} atomically. */
    public static void writeText(Path target, TextContent content) throws IOException {
        writeBytes(target, out -> {
            Writer w = new BufferedWriter(new java.io.OutputStreamWriter(out, StandardCharsets.UTF_8), 1 << 16);
            content.writeTo(w);
            w.flush();
        });
    }

    /**
     * Writes bytes to {@code target} atomically; parent folders are created. A symbolic link is
     * written through: the file it points to is replaced (atomically, next to that file) and the link
     * stays. A target that exists and is not a regular file (a FIFO, a device such as
     * {@code /dev/stdout}) is written directly, without a temporary file, and never replaced.
     * Temporaries of {@code target} that an earlier run left behind (killed mid-write) are deleted
     * first. A failure while writing is a {@link FileSystemException} naming {@code target}.
     */
    public static void writeBytes(Path target, StreamContent content) throws IOException {
        Path absolute = throughLinks(target.toAbsolutePath());
        if (Files.isDirectory(absolute)) {
            throw new FileSystemException(target.toString(), null, "is a folder, expected a file name");
        }
        if (Files.exists(absolute) && !Files.isRegularFile(absolute)) {
            try (OutputStream out = new java.io.BufferedOutputStream(
                    Files.newOutputStream(absolute, StandardOpenOption.WRITE), 1 << 16)) {
                content.writeTo(out);
            } catch (FileSystemException e) {
                throw e;
            } catch (IOException e) {
                throw named(target, e);
            }
            return;
        }
        Path dir = absolute.getParent();
        Files.createDirectories(dir);
        deleteStaleTemporaries(absolute);
        Path tmp = Files.createTempFile(dir, temporaryPrefix(absolute), TEMPORARY_SUFFIX);
        Pending.FILES.add(tmp);
        boolean moved = false;
        // the lock tells a later run that this temporary is in use (see deleteStaleTemporaries); it is
        // held until the file has its name
        try (FileChannel channel = FileChannel.open(tmp, StandardOpenOption.WRITE);
                FileLock lock = channel.lock()) {
            givePermissions(tmp, absolute);
            try {
                // content that closes its stream (a JSON or image writer) must not close the channel
                OutputStream out = new java.io.BufferedOutputStream(Channels.newOutputStream(channel), 1 << 16) {
                    @Override
                    public void close() throws IOException {
                        flush();
                    }
                };
                content.writeTo(out);
                out.flush();
            } catch (FileSystemException e) {
                throw e;
            } catch (IOException e) {
                throw named(target, e);
            }
            try {
                Files.move(tmp, absolute, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, absolute, StandardCopyOption.REPLACE_EXISTING);
            }
            moved = true;
        } finally {
            try {
                if (!moved) {
                    Files.deleteIfExists(tmp);
                }
            } finally {
                Pending.FILES.remove(tmp);
            }
        }
    }

    private static final String TEMPORARY_SUFFIX = ".tmp";

    /** ".NAME": the temporaries of NAME are ".NAME" + digits + ".tmp" ({@link Files#createTempFile}). */
    private static String temporaryPrefix(Path target) {
        return "." + target.getFileName();
    }

    /** "No space left on device" and the like name no file: name the one being written. */
    private static FileSystemException named(Path target, IOException e) {
        FileSystemException named = new FileSystemException(target.toString(), null,
                e.getMessage() == null ? e.toString() : e.getMessage());
        named.initCause(e);
        return named;
    }

    /** {@code path} with symbolic links followed to the file they name (which may not exist yet). */
    static Path throughLinks(Path path) throws IOException {
        Path p = path;
        for (int hops = 0; Files.isSymbolicLink(p); hops++) {
            if (hops == 40) {
                throw new FileSystemException(path.toString(), null, "too many levels of symbolic links");
            }
            p = p.resolveSibling(Files.readSymbolicLink(p)).normalize();
        }
        return p;
    }

    /**
     * Deletes {@code .NAME<digits>.tmp} next to {@code target} that no live writer holds: a writer
     * locks its temporary until it is moved into place (a lock dies with its process, even on
     * SIGKILL), so one that can be locked was left by a run that did not finish.
     */
    private static void deleteStaleTemporaries(Path target) throws IOException {
        String prefix = temporaryPrefix(target);
        Path dir = target.getParent();
        try (DirectoryStream<Path> candidates = Files.newDirectoryStream(dir, p -> isTemporaryOf(p, prefix))) {
            for (Path p : candidates) {
                if (Pending.FILES.contains(p) || !Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
                    continue;
                }
                try (FileChannel channel = FileChannel.open(p, StandardOpenOption.WRITE);
                        FileLock lock = channel.tryLock()) {
                    if (lock != null) {
                        Files.deleteIfExists(p);
                    }
                } catch (OverlappingFileLockException | IOException e) {
                    // in use by this process, or not ours to delete: leave it
                }
            }
        }
    }

    private static boolean isTemporaryOf(Path p, String prefix) {
        String name = p.getFileName().toString();
        if (!name.startsWith(prefix) || !name.endsWith(TEMPORARY_SUFFIX)
                || name.length() <= prefix.length() + TEMPORARY_SUFFIX.length()) {
            return false;
        }
        for (int i = prefix.length(); i < name.length() - TEMPORARY_SUFFIX.length(); i++) {
            if (!Character.isDigit(name.charAt(i))) {
                return false;
            }
        }
        return true;
    }

    /**
     * Temporary files are created owner-only (0600); an output should look like any other file the
     * user writes: the permissions of the file it replaces, or {@code rw-r--r--} for a new one.
     */
    private static void givePermissions(Path tmp, Path target) throws IOException {
        if (!Files.getFileStore(tmp).supportsFileAttributeView(PosixFileAttributeView.class)) {
            return;
        }
        Set<PosixFilePermission> permissions = Files.exists(target)
                ? Files.getPosixFilePermissions(target)
                : PosixFilePermissions.fromString("rw-r--r--");
        Files.setPosixFilePermissions(tmp, permissions);
    }

    /** Whether two paths name the same existing file, or the same path when either does not exist. */
    public static boolean sameFile(Path a, Path b) throws IOException {
        if (Files.exists(a) && Files.exists(b)) {
            return Files.isSameFile(a, b);
        }
        return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
    }
}
