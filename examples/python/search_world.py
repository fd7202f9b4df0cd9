"""A partially observed world in Python (docs/belief.md, docs/extending.md):
the Shapely world of shapely_world.py where a body may be at one of several
places (a discrete prior, `at {POSE: P, ...}` in the problem). The true place
is drawn once, seeded; the world keeps the belief beside it and answers the
prelude's tests from the belief, with the problem's confidence; `look` sees
the bodies whose true footprint meets the region looked at (each missed
with the sensor's miss probability, reported with its noise) and updates the
belief by Bayes' rule; a pick succeeds only where the body truly is.

    world = SearchWorld(seed=3)
    doc = hpn.solve("examples/python/domain.hpn", "examples/python/search.hpn", world=world)

Gaussian poses (`sigma`) are hpn's own world's; this one takes the prior's
poses alone.
"""
import math
import random

from shapely_world import EPS, Area, ShapelyWorld


class SearchWorld(ShapelyWorld):
    def __init__(self, seed=0, **kw):
        super().__init__(seed=seed, **kw)
        self.truth_rng = random.Random(7919 * seed + 1)
        self.looks = []  # (the region's pose, [(body, x, y), ...]) per look, for whoever runs the world

    def setup(self, spec):
        super().setup(spec)
        b = spec["belief"]
        self.miss, self.noise, self.confidence = b["miss"], b["noise"], b["confidence"]
        self.modes = {}  # body -> [[(x, y, theta), weight], ...] while its place is not known
        self.truth = dict(self.poses)
        for name, body in sorted(spec["bodies"].items()):
            if "prior" not in body:
                continue
            self.modes[name] = [[tuple(pose), p] for pose, p in body["prior"]]
            u, acc = self.truth_rng.random(), 0.0
            for pose, p in body["prior"]:
                acc += p
                if u < acc:
                    break
            self.truth[name] = tuple(pose)
            self.view(name)
        self.drawn = dict(self.truth)  # where the bodies truly were at the start

    # ---- the belief ----
    def view(self, body):
        """The body where it is most likely (the planner's view of it)."""
        modes = self.modes.get(body)
        if modes:
            self.poses[body] = max(modes, key=lambda m: m[1])[0]
            if modes[0][1] >= 1 - 1e-9 and len(modes) == 1:
                del self.modes[body]

    def probability(self, body, test):
        """The weight of the modes where `test(footprint)` holds."""
        return sum(w for pose, w in self.modes[body] if test(self.footprint(body, pose)))

    def normalise(self, body):
        total = sum(w for _, w in self.modes[body])
        if total <= 0:
            return  # nothing left likely: keep what was believed
        self.modes[body] = [[p, w / total] for p, w in self.modes[body] if w / total > 1e-12]
        self.view(body)

    # ---- the interface ----
    def fingerprint(self):
        return (super().fingerprint(), tuple(sorted((b, tuple((p, round(w, 6)) for p, w in m))
                                                    for b, m in self.modes.items())))

    def test(self, name, args):
        body = args[0] if name in ("in_region", "overlaps") else None
        if body in self.modes and body != self.held:
            region = self.geom(args[1])
            if name == "in_region":
                own = isinstance(args[1], Area) and args[1].pose is not None and \
                    any(math.hypot(p[0] - args[1].pose[0], p[1] - args[1].pose[1]) < EPS for p, _ in self.modes[body])
                bar = min(0.8, self.confidence) if own else self.confidence
                return self.believed(name, args) >= bar - 1e-12
            return self.believed(name, args) > 1 - self.confidence + 1e-12
        if name == "clear_except":
            region, keep = args
            return all(not self.test("overlaps", [b, region]) for b in self.others(None) if b not in keep)
        return super().test(name, args)

    def believed(self, name, args):
        """The probability the belief gives that the test answers true."""
        body = args[0] if name in ("in_region", "overlaps") else None
        if body not in self.modes or body == self.held:
            return 1.0 if self.test(name, args) else 0.0
        region = self.geom(args[1])
        if name == "in_region":
            return self.probability(body, lambda fp: region.buffer(EPS).contains(fp))
        return self.probability(body, lambda fp: fp.intersection(region).area > EPS)

    def test_true(self, name, args):
        view, self.poses = self.poses, dict(self.truth)
        modes, self.modes = self.modes, {}
        try:
            return super().test(name, args)
        finally:
            self.poses, self.modes = view, modes

    def call(self, name, args):
        if name in ("suggest_looks", "suggest_looks_away"):
            body, region, _state = args
            if body not in self.modes or body == self.held:
                return []
            r = self.geom(region)
            if name == "suggest_looks":
                pose = self.poses[body]  # the most likely place, looked at where it lies in r
                fp = self.footprint(body, pose)
                own = isinstance(region, Area) and region.pose is not None
                inside = math.hypot(pose[0] - region.pose[0], pose[1] - region.pose[1]) < EPS if own \
                    else r.buffer(EPS).contains(fp)
                return [Area(fp, pose)] if inside else []
            meeting = [(p, w) for p, w in self.modes[body] if self.footprint(body, p).intersection(r).area > EPS]
            if sum(w for _, w in meeting) >= 0.5:
                return []  # more likely there than not: a look would most likely see it
            return [Area(self.footprint(body, p), p) for p, _ in sorted(meeting, key=lambda m: -m[1])]
        return super().call(name, args)

    def execute(self, name, args):
        if name == "look":
            outcome = self.look(*args)
            self.executed.append((name, outcome))
            self._version += 1
            return outcome
        # The other primitives run against the true poses.
        view, self.poses = self.poses, dict(self.truth)
        for b in self.poses:
            if b == self.held:
                self.poses[b] = view[b]
        try:
            outcome = super().execute(name, args)
        finally:
            true_now, self.poses = self.poses, view
        self.truth.update({b: p for b, p in true_now.items() if b != self.held})
        if name == "pick" and outcome is not None and args[0] in self.modes and args[1].pose is not None:
            # The grasp closed on nothing: it is not there.
            self.modes[args[0]] = [[p, 0.0 if math.hypot(p[0] - args[1].pose[0], p[1] - args[1].pose[1]) < EPS
                                    else w] for p, w in self.modes[args[0]]]
            self.normalise(args[0])
        if name == "place" and outcome is None:
            self.poses[args[0]] = self.truth[args[0]]
            self.modes.pop(args[0], None)
        return outcome

    def look(self, region, path):
        seen = self.geom(region)
        detections = []
        for b in sorted(self.truth):
            if b == self.held or self.footprint(b, self.truth[b]).intersection(seen).area <= EPS:
                continue
            if self.rng.random() < self.miss:
                continue
            x, y, _ = self.truth[b]
            detections.append((b, x + self.rng.gauss(0, self.noise), y + self.rng.gauss(0, self.noise)))
        found = {b for b, _, _ in detections}
        for b in list(self.modes):
            if b in found:
                # A discrete prior seen: the place nearest what was reported.
                _, x, y = next(d for d in detections if d[0] == b)
                best = min(self.modes[b], key=lambda m: math.hypot(m[0][0] - x, m[0][1] - y))
                self.modes[b] = [[best[0], 1.0]]
                self.view(b)
            else:
                self.modes[b] = [[p, w * self.miss if self.footprint(b, p).intersection(seen).area > EPS else w]
                                 for p, w in self.modes[b]]
                self.normalise(b)
        self.looks.append((region.pose, detections))
        return {"detections": detections}
