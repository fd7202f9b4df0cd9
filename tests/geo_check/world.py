"""The static world of an hpn problem, read from the problem file's
`world { }` block by a parser of its own (docs/language.md section 5,
/work/shared/spec/WORLD.md), sharing nothing with hpn: the workspace, the
robot's shape and home, the named regions, the obstacles, and each body's
shape and start pose; also the problem's goal literals and its
`# hpn-test` lines.

Statements: `workspace AREA`, `robot SHAPE at POSE`, `home POSE`,
`region NAME = AREA`, `obstacle AREA`, `body NAME SHAPE at POSE`, where
AREA is `rect(x0, y0, x1, y1)` or `polygon((x, y), ...)` in world
coordinates, SHAPE is `box(w, h)` (centred on the origin) or
`polygon(...)` around the origin, and POSE is `(x, y[, theta])`.
Without `workspace`, the workspace is the bounding box of the home
position, the obstacles' and regions' vertices and the bodies' positions,
grown by 1 m (docs/builtins.md); without `home`, home is the robot's pose."""
import re

TOKEN = re.compile(r"\s+|#[^\n]*|(?P<num>-?[0-9]+(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?)"
                   r"|(?P<id>[A-Za-z_][A-Za-z0-9_]*)|(?P<str>\"(?:\\.|[^\"\\\n])*\")|(?P<p>[(){},=<>!+*/-])")


class ParseError(Exception):
    pass


def tokens(text):
    """(kind, text, line) for every token; comments and blanks dropped."""
    out, pos, line = [], 0, 1
    while pos < len(text):
        m = TOKEN.match(text, pos)
        if not m:
            out.append(("other", text[pos], line))
            pos += 1
            continue
        kind = m.lastgroup
        if kind:
            out.append((kind, m.group(), line))
        line += m.group().count("\n")
        pos = m.end()
    return out


class World:
    """Polygons are lists of (x, y); poses (x, y, theta)."""

    def __init__(self):
        self.workspace = None      # polygon, world coordinates
        self.robot = None          # polygon around the robot's origin
        self.robot_pose = None
        self.home = None
        self.regions = {}          # name -> polygon
        self.obstacles = []        # (label, polygon)
        self.bodies = {}           # name -> (polygon around its origin, start pose)
        # BELIEF.md: name -> ("sigma", s) or ("prior", [((x, y, theta), p), ...]) for each
        # body whose pose is uncertain, and the grasp tolerance
        self.uncertain = {}
        self.grasp_tolerance = 0.02
        self.goal = []             # (fluent, [args], value) literals of every `goal`


class _Parser:
    def __init__(self, toks):
        self.t, self.i = toks, 0

    def peek(self, k=0):
        return self.t[self.i + k] if self.i + k < len(self.t) else ("eof", "", self.t[-1][2] if self.t else 1)

    def next(self):
        tok = self.peek()
        self.i += 1
        return tok

    def expect(self, text):
        tok = self.next()
        if tok[1] != text:
            raise ParseError(f"line {tok[2]}: expected '{text}', found '{tok[1]}'")
        return tok

    def number(self):
        tok = self.next()
        if tok[0] != "num":
            raise ParseError(f"line {tok[2]}: expected a number, found '{tok[1]}'")
        return float(tok[1])

    def point(self):
        self.expect("(")
        x = self.number()
        self.expect(",")
        y = self.number()
        self.expect(")")
        return (x, y)

    def pose(self):
        self.expect("(")
        x = self.number()
        self.expect(",")
        y = self.number()
        theta = 0.0
        if self.peek()[1] == ",":
            self.next()
            theta = self.number()
        self.expect(")")
        return (x, y, theta)

    def shape(self, area):
        kind = self.next()
        if kind[1] == "polygon":
            self.expect("(")
            pts = [self.point()]
            while self.peek()[1] == ",":
                self.next()
                pts.append(self.point())
            self.expect(")")
            return pts
        want = "rect" if area else "box"
        if kind[1] != want:
            raise ParseError(f"line {kind[2]}: expected {want}(...) or polygon(...), found '{kind[1]}'")
        self.expect("(")
        nums = [self.number()]
        while self.peek()[1] == ",":
            self.next()
            nums.append(self.number())
        self.expect(")")
        if area:
            x0, y0, x1, y1 = nums
        else:
            w, h = nums
            x0, y0, x1, y1 = -w / 2, -h / 2, w / 2, h / 2
        return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]

    def name(self):
        tok = self.next()
        if tok[0] != "id":
            raise ParseError(f"line {tok[2]}: expected a name, found '{tok[1]}'")
        return tok[1]

    def world_block(self, w, lines):
        self.expect("{")
        while self.peek()[1] != "}":
            kind, word, line = self.next()
            if kind == "eof":
                raise ParseError("the world block is not closed")
            if word == "workspace":
                w.workspace = self.shape(True)
            elif word == "robot":
                w.robot = self.shape(False)
                self.expect("at")
                w.robot_pose = self.pose()
            elif word == "home":
                w.home = self.pose()
            elif word == "region":
                n = self.name()
                self.expect("=")
                w.regions[n] = self.shape(True)
            elif word == "obstacle":
                w.obstacles.append((f"obstacle at line {line} ({lines[line - 1].strip()})", self.shape(True)))
            elif word == "body":
                n = self.name()
                shape = self.shape(False)
                self.expect("at")
                if self.peek()[1] == "{":
                    self.next()
                    prior = []
                    while True:
                        pose = self.pose()
                        self.expect(":")
                        prior.append((pose, self.number()))
                        if self.peek()[1] != ",":
                            break
                        self.next()
                    self.expect("}")
                    w.uncertain[n] = ("prior", prior)
                    w.bodies[n] = (shape, prior[0][0])
                else:
                    w.bodies[n] = (shape, self.pose())
                    if self.peek()[1] == "sigma":
                        self.next()
                        sigma = self.number()
                        if sigma > 0:
                            w.uncertain[n] = ("sigma", sigma)
            elif word == "sensor":
                while self.peek()[1] in ("range", "noise", "miss"):
                    self.next()
                    self.number()
            elif word == "grasp":
                self.expect("tolerance")
                w.grasp_tolerance = self.number()
            elif word == "confidence":
                self.number()
            else:
                raise ParseError(f"line {line}: unknown world statement '{word}'")
        self.expect("}")

    def literal(self):
        """[not] F(args) [= value] -> (F, args, value)."""
        negated = False
        if self.peek()[1] == "not":
            self.next()
            negated = True
        f = self.name()
        args = []
        if self.peek()[1] == "(":
            self.next()
            while self.peek()[1] != ")":
                tok = self.next()
                if tok[0] == "eof":
                    raise ParseError("a goal literal is not closed")
                if tok[1] != ",":
                    args.append(tok[1])
            self.next()
        value = "true"
        if self.peek()[1] == "=":
            self.next()
            value = self.next()[1]
        if negated:
            value = {"true": "false", "false": "true"}.get(value, value)
        return (f, args, value)


STATEMENTS = {"problem", "object", "world", "init", "goal", "import"}


def parse(text):
    """The World of a problem's text; ParseError when it has no world block
    or one this parser cannot read."""
    toks = tokens(text)
    lines = text.split("\n")
    p = _Parser(toks)
    w = World()
    seen = False
    while p.peek()[0] != "eof":
        kind, word, _ = p.peek()
        if kind == "id" and word == "world" and p.peek(1)[1] == "{":
            p.next()
            p.world_block(w, lines)
            seen = True
        elif kind == "id" and word == "goal" and p.peek(1)[0] == "id":
            p.next()
            w.goal.append(p.literal())
            while p.peek()[1] in (",", "and"):
                p.next()
                w.goal.append(p.literal())
        else:
            p.next()
    if not seen:
        raise ParseError("the problem has no world block")
    if w.robot is None:
        raise ParseError("the world has no robot")
    if w.home is None:
        w.home = w.robot_pose
    if w.workspace is None:
        xs = [w.home[0]] + [x for _, poly in w.obstacles for x, _ in poly]
        ys = [w.home[1]] + [y for _, poly in w.obstacles for _, y in poly]
        for poly in w.regions.values():
            xs += [x for x, _ in poly]
            ys += [y for _, y in poly]
        for _, pose in w.bodies.values():
            xs.append(pose[0])
            ys.append(pose[1])
        x0, y0, x1, y1 = min(xs) - 1, min(ys) - 1, max(xs) + 1, max(ys) + 1
        w.workspace = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return w


def has_world(text):
    """Does the problem text have a `world { }` block (by its tokens, not a grep)?"""
    toks = tokens(text)
    return any(t[0] == "id" and t[1] == "world" and i + 1 < len(toks) and toks[i + 1][1] == "{"
               for i, t in enumerate(toks))


TEST_LINE = re.compile(r"^#\s*hpn-test(?:\s+(\w+))?\s*:(.*)$", re.M)


def test_cases(text):
    """[(name, options)] of the runs `hpn test` makes of a problem (docs/cli.md):
    the plain one (the options of its `# hpn-test: OPTIONS` line, or none;
    left out for `# hpn-test: none REASON`), then one per
    `# hpn-test NAME: OPTIONS` line."""
    lines = [(m.group(1) or "", m.group(2).split()) for m in TEST_LINE.finditer(text)]
    unnamed = [opts for name, opts in lines if not name]
    plain = unnamed[0] if unnamed else []
    return ([("", plain)] if plain[:1] != ["none"] else []) + [(n, o) for n, o in lines if n]
