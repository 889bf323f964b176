package io.github.iksolver.cli;

import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * {@code solve --batch}: one goal a line in, one answer a line out, in order, on several threads.
 * Every line stands alone: a line that cannot be read (or whose {@code --start} does not fit the
 * robot) gets an error line in its place, naming its line number, and the others are answered.
 * The calling thread reads the lines in chunks and hands each to the threads as it is read; each
 * thread parses, solves and writes (into bytes) its chunks with a solver of its own; the calling
 * thread then writes the chunks out in order as they are done. So reading overlaps the answering,
 * which runs on every core, and the bytes out are the same whatever the number of threads (every
 * solve is bounded by work, not time).
 */
final class BatchRun {
    /** Lines a thread takes at a time: enough to make the hand-over cheap, few enough to start printing soon. */
    static final int CHUNK = 512;

    private final JointSystem robot;
    private final String source;
    private final boolean json;
    private final String[] names;
    private final double[] zeros;
    /** The robot's tips, whose goals a line names with {@code --tip} when there are several. */
    private final List<String> tips;
    /** The chunks read and not yet taken by a thread; a chunk of no lines says the input ended. */
    private final BlockingQueue<Chunk> waiting = new LinkedBlockingQueue<>();
    /** The lines that got an error, counted by the threads (atomic). */
    private final AtomicInteger failed = new AtomicInteger();

    /** Lines of the input, their numbers in it, and the bytes of their answers once a thread has written them. */
    private static final class Chunk {
        final String[] lines;
        final int[] numbers;
        final int count;
        /** Completed by the thread that answered the chunk, read by the printing thread. */
        final CompletableFuture<byte[]> answers = new CompletableFuture<>();

        Chunk(String[] lines, int[] numbers, int count) {
            this.lines = lines;
            this.numbers = numbers;
            this.count = count;
        }
    }

    private BatchRun(JointSystem robot, IkSolver solver, String source, boolean json) {
        this.robot = robot;
        this.source = source;
        this.json = json;
        this.tips = robot.getEndEffectorNames();
        int n = solver.getNumJoints();
        names = new String[n];
        zeros = GoalLine.zerosWithinLimits(solver);
        for (int j = 0; j < n; j++) {
            names[j] = Answers.name(robot.get(j).getName(), json);
        }
    }

    /**
     * Answers every goal line of {@code reader} ({@code #} comments and blank lines have none).
     *
     * @return how many lines got an error line instead of an answer
     */
    static int run(JointSystem robot, IkSolver solver, LineReader reader, String source, int threads,
                   boolean json, OutputStream out) throws IOException {
        BatchRun batch = new BatchRun(robot, solver, source, json);
        Thread[] started = new Thread[threads];
        for (int w = 0; w < threads; w++) {
            // Each thread its own solver: a solver's work arrays are its own.
            started[w] = new Thread(batch.new Worker(w == 0 ? solver : robot.newSolver()), "iksolver-batch-" + w);
            started[w].setDaemon(true);
            started[w].start();
        }
        // The threads answer while the input is still being read.
        List<Chunk> chunks = new ArrayList<>();
        try {
            batch.read(reader, chunks);
        } finally {
            for (int w = 0; w < threads; w++) {
                batch.waiting.add(new Chunk(new String[0], new int[0], 0));
            }
        }
        for (Chunk chunk : chunks) {
            out.write(chunk.answers.join());
        }
        out.flush();
        return batch.failed.get();
    }

    private void read(LineReader reader, List<Chunk> chunks) throws IOException {
        int number = 0;
        String[] lines = new String[CHUNK];
        int[] numbers = new int[CHUNK];
        int count = 0;
        for (String line = reader.next(); line != null; line = reader.next()) {
            number++;
            String text = line.strip();
            if (text.isEmpty() || text.startsWith("#")) {
                continue;
            }
            lines[count] = text;
            numbers[count++] = number;
            if (count == CHUNK) {
                hand(new Chunk(lines, numbers, count), chunks);
                lines = new String[CHUNK];
                numbers = new int[CHUNK];
                count = 0;
            }
        }
        if (count > 0) {
            hand(new Chunk(lines, numbers, count), chunks);
        }
    }

    private void hand(Chunk chunk, List<Chunk> chunks) {
        chunks.add(chunk);
        waiting.add(chunk);
    }

    /** Takes chunks until the input has ended. */
    private final class Worker implements Runnable {
        private final IkSolver solver;
        private final StringBuilder text = new StringBuilder(CHUNK * 160);
        private final double[] values = new double[zeros.length];

        Worker(IkSolver solver) {
            this.solver = solver;
        }

        @Override
        public void run() {
            while (true) {
                Chunk chunk;
                try {
                    chunk = waiting.take();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return;
                }
                if (chunk.count == 0) {
                    return;
                }
                try {
                    text.setLength(0);
                    for (int i = 0; i < chunk.count; i++) {
                        answer(chunk.lines[i], chunk.numbers[i]);
                        text.append('\n');
                    }
                    chunk.answers.complete(text.toString().getBytes(StandardCharsets.UTF_8));
                } catch (RuntimeException | Error e) {
                    // Never expected: the printing thread rethrows it rather than wait for ever.
                    chunk.answers.completeExceptionally(e);
                }
            }
        }

        private void answer(String line, int number) {
            GoalLine goal;
            try {
                goal = GoalLine.parse(Arrays.asList(GoalLine.words(line)), tips);
                if (goal.start() != null && goal.start().length != zeros.length) {
                    throw new UsageException("--start takes " + zeros.length + " values (one per joint), had "
                            + goal.start().length);
                }
            } catch (UsageException e) {
                failed.incrementAndGet();
                Answers.error(text, json, number, "--batch " + source + " line " + number + ": " + e.getMessage());
                return;
            }
            double[] start = goal.start() == null ? zeros : goal.start();
            IkSolver.Status status = goal.solve(solver, start, values);
            Answers.write(text, json, status, names, values, solver.getPositionError(), solver.getOrientationError());
        }
    }
}
