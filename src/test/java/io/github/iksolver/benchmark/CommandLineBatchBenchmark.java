package io.github.iksolver.benchmark;

import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.testing.Robots;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;

/**
 * {@code solve --batch} end to end, as a script meets it: 100,000 reachable UR5 full poses (FK of
 * random configurations within the limits, seed 42) in a file, then {@code java -jar JAR solve
 * ... --batch FILE --threads T} in fresh JVMs, one thread and two alternated, five times each,
 * wall time including the JVM's start; the answers must be the same bytes every time. Needs the
 * jar ({@code mvn -q -DskipTests package} first).
 *
 * <pre>mvn -q -DskipTests package &amp;&amp; mvn -q -P benchmark -DskipTests test
 * -Dbenchmark.main=io.github.iksolver.benchmark.CommandLineBatchBenchmark</pre>
 */
public final class CommandLineBatchBenchmark {
    private static final int GOALS = 100_000;
    private static final int RUNS = 5;

    private CommandLineBatchBenchmark() {
    }

    public static void main(String[] args) throws IOException, InterruptedException {
        Path jar = Path.of("target", "iksolver-0.1.0.jar");
        if (!Files.exists(jar)) {
            throw new IllegalStateException(jar + " is missing: mvn -q -DskipTests package first");
        }
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(42);
        Path goals = Files.createTempFile("goals", ".txt");
        Path answers = Files.createTempFile("answers", ".txt");
        try (BufferedWriter out = Files.newBufferedWriter(goals)) {
            for (int i = 0; i < GOALS; i++) {
                double[] values = Robots.randomValues(random, solver);
                Point3Df p = solver.getEndEffectorPos(values);
                Quaternion q = solver.getEndEffectorOrientation(values);
                out.write("--pose " + p.getX() + "," + p.getY() + "," + p.getZ() + "," + q.getW() + "," + q.getX() + ","
                        + q.getY() + "," + q.getZ() + "\n");
            }
        }
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        byte[] first = null;
        double[][] seconds = new double[2][RUNS];
        try {
            for (int run = 0; run < RUNS; run++) {
                for (int threads = 1; threads <= 2; threads++) {
                    List<String> command = new ArrayList<>(List.of(java, "-jar", jar.toString(), "solve", "--urdf",
                            Robots.urdf("ur5").toString(), "--base", "base_link", "--tip", "ee_link", "--batch",
                            goals.toString(), "--threads", Integer.toString(threads)));
                    long start = System.nanoTime();
                    Process process = new ProcessBuilder(command).redirectOutput(answers.toFile())
                            .redirectError(ProcessBuilder.Redirect.INHERIT).start();
                    if (process.waitFor() != 0) {
                        throw new IllegalStateException("the batch failed: " + command);
                    }
                    seconds[threads - 1][run] = (System.nanoTime() - start) / 1e9;
                    byte[] bytes = Files.readAllBytes(answers);
                    if (first == null) {
                        first = bytes;
                    } else if (!Arrays.equals(first, bytes)) {
                        throw new IllegalStateException("the answers differ on " + threads + " threads, run " + run);
                    }
                }
            }
        } finally {
            Files.delete(goals);
            Files.delete(answers);
        }
        for (int threads = 1; threads <= 2; threads++) {
            double[] times = seconds[threads - 1].clone();
            Arrays.sort(times);
            System.out.printf(Locale.ROOT, "%d thread%s: %.2f to %.2f s (median %.2f), the same %d answers each time%n",
                    threads, threads == 1 ? "" : "s", times[0], times[RUNS - 1], times[RUNS / 2], GOALS);
        }
    }
}
