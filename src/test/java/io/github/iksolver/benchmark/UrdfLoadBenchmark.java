package io.github.iksolver.benchmark;

import io.github.iksolver.ik.JointSystem;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Reading a big robot description as a user's program meets it: a chain of N links (default
 * 10,000; every joint with an origin, an axis and limits), {@code JointSystem.fromUrdf} timed once
 * in this JVM, then {@code -Dwarm=K} more times. Run it in a fresh JVM for each cold figure:
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.UrdfLoadBenchmark
 * -Dbenchmark.include=10000</pre>
 */
public final class UrdfLoadBenchmark {
    private UrdfLoadBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        int links = args.length > 0 && !args[0].startsWith("io.github") ? Integer.parseInt(args[0]) : 10_000;
        Path file = Files.createTempFile("chain", ".urdf");
        StringBuilder text = new StringBuilder(
                "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"l0\"/>\n");
        for (int j = 1; j <= links; j++) {
            text.append("<link name=\"l").append(j).append("\"/>\n<joint name=\"j").append(j)
                    .append("\" type=\"revolute\"><parent link=\"l").append(j - 1)
                    .append("\"/><child link=\"l").append(j)
                    .append("\"/><origin xyz=\"0.01 0 0\" rpy=\"0 0 0\"/><axis xyz=\"")
                    .append(j % 2 == 0 ? "0 0 1" : "0 1 0")
                    .append("\"/><limit lower=\"-1.5708\" upper=\"1.5708\" effort=\"1\" velocity=\"1\"/></joint>\n");
        }
        Files.writeString(file, text.append("</robot>\n"));
        try {
            for (int run = 0; run <= Integer.getInteger("warm", 0); run++) {
                long start = System.nanoTime();
                JointSystem chain = JointSystem.fromUrdf(file, "l0", "l" + links);
                long took = System.nanoTime() - start;
                System.out.printf(Locale.ROOT, "%s: %d joints (%d bytes) read in %.1f ms%n", run == 0 ? "cold" : "warm",
                        chain.getNumJoints(), Files.size(file), took / 1e6);
            }
        } finally {
            Files.delete(file);
        }
    }
}
