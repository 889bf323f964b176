package io.github.iksolver.viewer.files;

import java.io.IOException;
import java.io.InputStream;
import java.lang.ref.SoftReference;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * File access for model loaders, contained and bounded: a file is read only if it is a regular
 * file no larger than a cap (read as a stream, so a file that grows while read, or a device that
 * claims no size, cannot exceed it), and a file that a model names (a material library, a mesh of
 * a robot) is found only inside the folder the model allows.
 */
public final class ModelFiles {
    private ModelFiles() {
    }

    /** Thrown when a file is larger than the cap, so that callers can say so in their own terms. */
    public static final class TooLargeException extends IOException {
        private static final long serialVersionUID = 1L;

        public TooLargeException(Path file, long cap) {
            super(file + ": larger than the limit of " + cap + " bytes");
        }
    }

    /** The largest buffer kept for reuse between reads (64 MiB): a larger file gets a buffer of its own. */
    static final int REUSED_BUFFER_BYTES = 64 << 20;
    /**
     * One buffer per thread, reused from one read to the next, so that loading many model files
     * allocates no new buffer for each; held softly, so that the collector may take it back. Its
     * contents are valid until the thread's next {@link #readReusing}, and never leave the loader.
     */
    private static final ThreadLocal<SoftReference<byte[]>> BUFFER = new ThreadLocal<>();

    /** A file's bytes: the first {@code length} of {@code bytes}. */
    public record Contents(byte[] bytes, int length) {
    }

    /**
     * Reads a file into this thread's reused buffer (see {@link #BUFFER}).
     *
     * @throws TooLargeException if it holds more than {@code cap} bytes
     * @throws IOException if it is not a regular file or cannot be read
     */
    public static Contents readReusing(Path file, long cap) throws IOException {
        long size = check(file, cap);
        SoftReference<byte[]> kept = BUFFER.get();
        byte[] buffer = kept == null ? null : kept.get();
        if (buffer == null || buffer.length < size + 1) {
            buffer = new byte[(int) Math.max(size + 1, 1 << 16)];
            if (buffer.length <= REUSED_BUFFER_BYTES) {
                BUFFER.set(new SoftReference<>(buffer));
            }
        }
        return fill(file, buffer, cap);
    }

    /**
     * @return the file's bytes, in an array of their own
     * @throws TooLargeException if it holds more than {@code cap} bytes
     * @throws IOException if it is not a regular file or cannot be read
     */
    public static byte[] read(Path file, long cap) throws IOException {
        long size = check(file, cap);
        Contents contents = fill(file, new byte[(int) size + 1], cap);
        return Arrays.copyOf(contents.bytes(), contents.length());
    }

    /** @return the file's size, once it is known to be a regular file no larger than {@code cap} */
    private static long check(Path file, long cap) throws IOException {
        if (!Files.exists(file)) {
            throw new java.nio.file.NoSuchFileException(file.toString());
        }
        if (!Files.isRegularFile(file)) {
            throw new IOException(file + ": not a regular file");
        }
        long size = Files.size(file);
        if (size > cap) {
            throw new TooLargeException(file, cap);
        }
        return size;
    }

    /**
     * Reads the whole file into {@code buffer}, growing it (into an array of its own) only if the
     * file grew since its size was read, and never past {@code cap}.
     */
    private static Contents fill(Path file, byte[] buffer, long cap) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            int length = 0;
            while (true) {
                if (length == buffer.length) {
                    if (length > cap) {
                        throw new TooLargeException(file, cap);
                    }
                    buffer = Arrays.copyOf(buffer,
                            (int) Math.min(Math.min(cap + 1, Integer.MAX_VALUE - 8), 2L * length));
                }
                int read = in.read(buffer, length, buffer.length - length);
                if (read < 0) {
                    break;
                }
                length += read;
            }
            if (length > cap) {
                throw new TooLargeException(file, cap);
            }
            return new Contents(buffer, length);
        }
    }

    /**
     * The file that {@code name} names, as a model wrote it relative to its own folder
     * {@code base}, if that lies inside {@code root}; null if it names a place outside: an
     * absolute path, a path that climbs out with {@code ..}, or a symbolic link that leads out.
     */
    public static Path inside(Path root, Path base, String name) {
        Path relative;
        try {
            relative = Path.of(name);
        } catch (InvalidPathException e) {
            return null;
        }
        if (relative.isAbsolute() || relative.getRoot() != null || name.startsWith("/") || name.startsWith("\\")
                || name.matches("^[A-Za-z]:.*")) {
            return null;
        }
        Path allowed = root.toAbsolutePath().normalize();
        Path resolved = base.toAbsolutePath().normalize().resolve(relative).normalize();
        if (!resolved.startsWith(allowed)) {
            return null;
        }
        if (Files.exists(resolved, LinkOption.NOFOLLOW_LINKS)) {
            try {
                if (!resolved.toRealPath().startsWith(allowed.toRealPath())) {
                    return null;
                }
            } catch (IOException e) {
                return null;
            }
        }
        return resolved;
    }
}
