package io.github.iksolver.benchmark;

import org.openjdk.jmh.profile.GCProfiler;
import org.openjdk.jmh.results.Result;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.RunnerException;
import org.openjdk.jmh.runner.options.Options;
import org.openjdk.jmh.runner.options.OptionsBuilder;

import java.util.Collection;

/**
 * Runs the JMH benchmarks with the allocation profiler and prints the table of the benchmarks page: time per
 * operation and bytes allocated per operation. Arguments, if any, are a regular expression that
 * selects benchmarks.
 */
public final class BenchmarkMain {
    private BenchmarkMain() {
    }

    public static void main(String[] args) throws RunnerException {
        String include = args.length > 0 ? args[0] : "io.github.iksolver";
        Options options = new OptionsBuilder()
                .include(include)
                .addProfiler(GCProfiler.class)
                .build();
        Collection<RunResult> results = new Runner(options).run();
        System.out.println();
        System.out.println("| benchmark | parameters | time per op | bytes per op |");
        System.out.println("|---|---|---:|---:|");
        for (RunResult run : results) {
            Result<?> primary = run.getPrimaryResult();
            Result<?> allocation = run.getSecondaryResults().get("gc.alloc.rate.norm");
            String name = run.getParams().getBenchmark();
            StringBuilder parameters = new StringBuilder();
            for (String key : run.getParams().getParamsKeys()) {
                parameters.append(key).append('=').append(run.getParams().getParam(key)).append(' ');
            }
            System.out.printf("| %s | %s | %.3f ± %.3f %s | %s |%n",
                    name.substring(name.lastIndexOf('.') + 1), parameters.toString().trim(),
                    primary.getScore(), primary.getScoreError(), primary.getScoreUnit(),
                    allocation == null ? "n/a" : String.format("%.0f", allocation.getScore()));
        }
    }
}
