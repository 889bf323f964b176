package io.github.iksolver.cli;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;

/**
 * The lines of a stream of UTF-8, as {@link java.io.BufferedReader#readLine} splits them (at
 * {@code \n}, {@code \r\n} or a lone {@code \r}), each decoded on its own, a malformed byte as
 * U+FFFD, so that a bad byte spoils its own line only. Split over bytes rather than characters:
 * a batch's reading thread feeds every solving thread, and in a fresh JVM the JDK's reader
 * was a good part of its time.
 */
final class LineReader {
    private final InputStream in;
    private byte[] buffer = new byte[1 << 16];
    /** The bytes not yet returned: {@code buffer[start, end)}. */
    private int start;
    private int end;
    private boolean ended;
    /** The last line ended at a {@code \r}: a {@code \n} right after it belongs to that end. */
    private boolean afterReturn;

    LineReader(InputStream in) {
        this.in = in;
    }

    /** The next line, without its end, or null when the stream has ended. */
    String next() throws IOException {
        int scanned = start;
        while (true) {
            if (afterReturn && scanned < end) {
                afterReturn = false;
                if (buffer[scanned] == '\n') {
                    start = ++scanned;
                }
            }
            for (int i = scanned; i < end; i++) {
                byte b = buffer[i];
                if (b == '\n' || b == '\r') {
                    String line = new String(buffer, start, i - start, StandardCharsets.UTF_8);
                    afterReturn = b == '\r';
                    start = i + 1;
                    return line;
                }
            }
            if (ended) {
                if (start == end) {
                    return null;
                }
                String line = new String(buffer, start, end - start, StandardCharsets.UTF_8);
                start = end;
                return line;
            }
            scanned = fill();
        }
    }

    /** Reads more bytes after the unread ones, moved to the front; returns where scanning resumes. */
    private int fill() throws IOException {
        int unread = end - start;
        if (unread == buffer.length) {
            byte[] larger = new byte[buffer.length * 2];
            System.arraycopy(buffer, start, larger, 0, unread);
            buffer = larger;
        } else {
            System.arraycopy(buffer, start, buffer, 0, unread);
        }
        start = 0;
        end = unread;
        int read = in.read(buffer, end, buffer.length - end);
        if (read < 0) {
            ended = true;
        } else {
            end += read;
        }
        return unread;
    }
}
