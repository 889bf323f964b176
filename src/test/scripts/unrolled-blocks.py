#!/usr/bin/env python3
"""Prints the unrolled 3 x 3 and 6 x 6 Gram, Cholesky and solve methods of BranchSystem (packed
lower triangles, reciprocal pivots). Written out rather than looped: loops this short run several
times slower on HotSpot. Run: python3 src/test/scripts/unrolled-blocks.py"""


def index(i, j):
    return i * (i + 1) // 2 + j


def gram(m):
    out = [f"    /** The packed lower triangle of the Gram matrix of the free joints whose rows are exactly {{@code [a, a + {m})}}. */",
           f"    private void gram{m}(StepSystem system, int a, int p) {{"]
    out += [f"        double g{i}{j} = 0;" for i in range(m) for j in range(i + 1)]
    out += ["        double[] c = system.columns;", "        int rows = system.rows;",
            "        for (int j = 0; j < system.n; j++) {",
            f"            if (!system.free[j] || system.rowFrom[j] != a || system.rowTo[j] != a + {m}) {{",
            "                continue;", "            }", "            int o = rows * j + a;"]
    out += [f"            double c{i} = c[o + {i}];" for i in range(m)]
    out += [f"            g{i}{j} += c{i} * c{j};" for i in range(m) for j in range(i + 1)]
    out += ["        }"]
    out += [f"        blocks[p + {index(i, j)}] = g{i}{j};" for i in range(m) for j in range(i + 1)]
    return "\n".join(out + ["    }", ""])


def factor(m):
    out = [f"    /** Factors the packed lower triangle of a {m} × {m} block at {{@code p}} (plus {{@code d}} on the diagonal) in place; reciprocal pivots at {{@code inverse[q..q + {m})}}. */",
           f"    private boolean factor{m}(int p, int q, double d) {{"]
    out += [f"        double a{i}{j} = blocks[p + {index(i, j)}];" for i in range(m) for j in range(i + 1)]
    for i in range(m):
        for j in range(i):
            terms = " - ".join(f"l{i}{k} * l{j}{k}" for k in range(j))
            out.append(f"        double l{i}{j} = ({'a%d%d - %s' % (i, j, terms)}) * i{j};" if terms
                       else f"        double l{i}{j} = a{i}{j} * i{j};")
        terms = " - ".join(f"l{i}{k} * l{i}{k}" for k in range(i))
        out.append(f"        double s{i} = a{i}{i} + d" + (" - " + terms if terms else "") + ";")
        out += [f"        if (!(s{i} > 0)) {{", "            return false;", "        }",
                f"        double i{i} = 1 / Math.sqrt(s{i});"]
    for i in range(m):
        out += [f"        blocks[p + {index(i, j)}] = l{i}{j};" for j in range(i)]
        out.append(f"        inverse[q + {i}] = i{i};")
    return "\n".join(out + ["        return true;", "    }", ""])


def solve(m):
    out = [f"    /** {{@code v[at..at + {m})}} ← the block's inverse times it, after {{@link #factor{m}}}. */",
           f"    private void solve{m}(int p, int q, double[] v, int at) {{"]
    out += [f"        double l{i}{j} = blocks[p + {index(i, j)}];" for i in range(m) for j in range(i)]
    out += [f"        double i{i} = inverse[q + {i}];" for i in range(m)]
    for i in range(m):
        terms = " - ".join(f"l{i}{k} * z{k}" for k in range(i))
        out.append(f"        double z{i} = (v[at + {i}]" + (" - " + terms if terms else "") + f") * i{i};")
    for i in reversed(range(m)):
        terms = " - ".join(f"l{k}{i} * y{k}" for k in range(i + 1, m))
        out.append(f"        double y{i} = (z{i}" + (" - " + terms if terms else "") + f") * i{i};")
    out += [f"        v[at + {i}] = y{i};" for i in range(m)]
    return "\n".join(out + ["    }", ""])


if __name__ == "__main__":
    print("\n".join([gram(3), gram(6), factor(3), solve(3), factor(6), solve(6)]))
