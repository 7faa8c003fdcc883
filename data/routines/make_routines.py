#!/usr/bin/env python3
"""Writes routines.json: 60 free-kick routines, 15 per zone, as a coach would draw them.

Frames (mirrored to the ball's side, see lib/plan/routines.hpp):
  G(x, y)  goal frame: x metres into the field from the opponent goal centre, y towards the ball's touch line
  A(x, y)  area frame: x metres in front of the opponent defence area's front edge
  B(x, y)  ball frame: x metres towards the opponent goal from the ball, y towards the ball's touch line
Behaviours: receive (stands in a receive zone), run (starts elsewhere, runs into the zone after
`delay`), decoy (runs to drag markers, not a receiver), screen (stands in a defender's path),
support (stays back for rebounds and balance).
Run: python3 data/routines/make_routines.py > data/routines/routines.json
"""
import json


def G(x, y): return {"frame": "goal", "x": x, "y": y}
def A(x, y): return {"frame": "area", "x": x, "y": y}
def B(x, y): return {"frame": "ball", "x": x, "y": y}


def role(name, behavior, target, start=None, delay=None, lob=None):
    r = {"name": name, "behavior": behavior, "target": target}
    if start is not None: r["start"] = start
    if delay is not None: r["delay"] = delay
    if lob is not None: r["lob"] = lob
    return r


R = []
def routine(name, zone, description, roles, shoot=True):
    R.append({"name": name, "zone": zone, "description": description, "shoot": shoot, "roles": roles})


# ---- corner kicks (ball within 1.2 m of the goal line, wide) --------------------------------
routine("corner-near-post", "corner", "Flat ball to the near post; the far-post runner is the second option.", [
    role("near-post", "receive", A(0.3, 0.8)),
    role("far-post", "run", A(0.3, -0.7), start=A(1.6, 0.0), delay=0.3),
    role("edge", "support", A(2.4, 0.2)),
    role("back", "support", G(4.3, -0.5))])
routine("corner-far-post", "corner", "Chip over the near defenders to the far post.", [
    role("far-post", "receive", A(0.3, -0.9)),
    role("near-decoy", "decoy", A(0.3, 0.9), start=A(1.5, 0.6), delay=0.0),
    role("penalty-spot", "receive", A(1.2, 0.0)),
    role("back", "support", G(4.2, 0.3))])
routine("corner-short", "corner", "Short pass to a robot coming towards the ball, who shoots or crosses.", [
    role("short", "run", G(1.4, 2.4), start=A(1.4, 1.2), delay=0.2),
    role("near-post", "receive", A(0.3, 0.7)),
    role("far-post", "receive", A(0.4, -0.8)),
    role("back", "support", G(4.4, 0.0))])
routine("corner-edge-of-area", "corner", "Pull-back to the edge of the area for a first-time shot.", [
    role("edge", "receive", A(1.0, 0.2)),
    role("screen-near", "screen", A(0.35, 0.5)),
    role("far-post", "run", A(0.35, -0.8), start=A(1.8, -0.4), delay=0.4),
    role("back", "support", G(4.3, 0.8))])
routine("corner-double-runner", "corner", "Two runners cross each other in front of the area; pass to the freer one.", [
    role("runner-a", "run", A(0.4, -0.6), start=A(1.4, 0.7), delay=0.2),
    role("runner-b", "run", A(0.4, 0.7), start=A(1.4, -0.6), delay=0.2),
    role("edge", "receive", A(1.6, 0.0)),
    role("back", "support", G(4.4, 0.4))])
routine("corner-screened-near", "corner", "A screen stands at the near post, the receiver arrives behind it.", [
    role("screen", "screen", A(0.3, 1.0)),
    role("near-runner", "run", A(0.6, 0.5), start=A(1.8, 0.8), delay=0.3),
    role("far-post", "receive", A(0.3, -0.9)),
    role("back", "support", G(4.2, -0.3))])
routine("corner-back-post-lob", "corner", "High ball to the back post beyond the keeper's reach.", [
    role("back-post", "receive", A(0.3, -1.3), lob=True),
    role("near-decoy", "decoy", A(0.4, 0.8), start=A(1.2, 0.4)),
    role("middle", "receive", A(0.9, -0.2)),
    role("back", "support", G(4.3, 0.0))])
routine("corner-wide-switch", "corner", "Switch to the far side of the area, away from the crowd.", [
    role("far-wide", "receive", A(0.5, -1.6)),
    role("near-post", "decoy", A(0.3, 0.8), start=A(1.0, 1.0)),
    role("middle", "run", A(0.5, -0.2), start=A(1.6, 0.4), delay=0.5),
    role("back", "support", G(4.2, 0.5))])
routine("corner-penalty-spot", "corner", "Ball to the penalty spot region, two screens in front.", [
    role("spot", "receive", A(0.9, 0.0)),
    role("screen-a", "screen", A(0.35, 0.4)),
    role("screen-b", "screen", A(0.35, -0.4)),
    role("back", "support", G(4.4, 0.0))])
routine("corner-late-runner", "corner", "Everybody waits; a late runner arrives at the near post.", [
    role("late-runner", "run", A(0.3, 0.6), start=A(2.4, 0.4), delay=0.8),
    role("far-post", "receive", A(0.3, -0.8)),
    role("decoy", "decoy", A(0.8, -0.3), start=A(0.8, 0.9)),
    role("back", "support", G(4.3, -0.6))])
routine("corner-overload-near", "corner", "Three attackers near the ball side; quick combination.", [
    role("near-a", "receive", A(0.3, 1.0)),
    role("near-b", "receive", A(1.0, 1.2)),
    role("near-c", "run", A(0.4, 0.3), start=A(1.5, 0.5), delay=0.3),
    role("back", "support", G(4.4, -0.4))])
routine("corner-overload-far", "corner", "Three attackers on the far side; the long pass.", [
    role("far-a", "receive", A(0.3, -0.9)),
    role("far-b", "receive", A(1.0, -1.1)),
    role("far-c", "run", A(0.5, -0.3), start=A(1.6, -0.8), delay=0.3),
    role("back", "support", G(4.3, 0.6))])
routine("corner-direct-shot", "corner", "Tight-angle direct shot; receivers only for the rebound.", [
    role("rebound-near", "receive", A(0.4, 0.6)),
    role("rebound-far", "receive", A(0.4, -0.7)),
    role("back", "support", G(4.3, 0.0))])
routine("corner-decoy-pair", "corner", "Two decoys pull the markers; the single receiver stays free.", [
    role("receiver", "receive", A(1.1, -0.4)),
    role("decoy-a", "decoy", A(0.35, 0.9), start=A(1.2, 0.2)),
    role("decoy-b", "decoy", A(0.35, -1.0), start=A(1.2, -1.0)),
    role("back", "support", G(4.3, 0.3))])
routine("corner-edge-runner-chip", "corner", "Chip to a runner arriving at the edge of the area.", [
    role("edge-runner", "run", A(0.8, -0.5), start=A(2.2, -0.2), delay=0.4),
    role("near-post", "receive", A(0.3, 0.8)),
    role("screen", "screen", A(0.4, -0.1)),
    role("back", "support", G(4.4, 0.5))])

# ---- side free kicks (attacking half, near a touch line) -----------------------------------
routine("side-cross-near", "side", "Cross to the near post zone.", [
    role("near-post", "receive", A(0.3, 0.8)),
    role("far-post", "receive", A(0.3, -0.8)),
    role("support-ball", "support", B(-1.0, -0.8)),
    role("back", "support", G(4.3, 0.0))])
routine("side-cross-far", "side", "Chip across to the far post.", [
    role("far-post", "receive", A(0.3, -1.0)),
    role("near-decoy", "decoy", A(0.3, 0.8), start=A(1.5, 0.8)),
    role("middle", "run", A(0.8, 0.0), start=A(1.8, 0.5), delay=0.4),
    role("back", "support", G(4.2, 0.6))])
routine("side-square-pass", "side", "Square pass inside to a robot with a view of the goal.", [
    role("inside", "receive", B(-0.6, -1.4)),
    role("near-post", "run", A(0.3, 0.6), start=A(1.4, 1.0), delay=0.3),
    role("far-post", "receive", A(0.4, -0.7)),
    role("back", "support", G(6.0, -1.2))])
routine("side-down-the-line", "side", "Ball down the touch line to a runner behind the defence.", [
    role("line-runner", "run", B(1.2, -0.6), start=B(0.6, -0.8), delay=0.2),
    role("box", "receive", A(0.5, 0.2)),
    role("inside", "receive", B(0.2, -1.8)),
    role("back", "support", G(6.0, -1.5))])
routine("side-one-two", "side", "Short pass and return run into space.", [
    role("wall", "receive", B(0.3, -1.0)),
    role("runner", "run", B(0.8, -1.0), start=B(-0.2, -1.6), delay=0.5),
    role("box", "receive", A(0.5, -0.3)),
    role("back", "support", G(4.4, -0.8))])
routine("side-edge-shot", "side", "Pass to the edge of the area for a shot.", [
    role("edge", "receive", A(1.2, 0.3)),
    role("screen-a", "screen", A(0.4, 0.6)),
    role("far-post", "run", A(0.3, -0.8), start=A(1.5, -0.5), delay=0.4),
    role("back", "support", G(4.3, 0.0))])
routine("side-switch-play", "side", "Long switch to the far side of the field.", [
    role("far-wing", "receive", A(0.8, -1.8)),
    role("middle", "receive", A(1.4, -0.2)),
    role("near-decoy", "decoy", A(0.4, 0.7), start=B(0.5, -0.8)),
    role("back", "support", G(6.0, -1.2))])
routine("side-lob-behind", "side", "Lob behind the defensive line into the area's edge.", [
    role("behind", "run", A(0.3, 0.0), start=A(1.6, 0.2), delay=0.4),
    role("decoy", "decoy", A(1.0, 0.9), start=A(1.0, 0.1)),
    role("far-post", "receive", A(0.3, -0.9)),
    role("back", "support", G(4.3, 0.4))])
routine("side-crowd-near", "side", "Three close options near the ball, quick release.", [
    role("close-a", "receive", B(0.7, -0.6)),
    role("close-b", "receive", B(-0.6, -0.8)),
    role("close-c", "run", B(0.6, -1.0), start=B(0.2, -1.4), delay=0.3),
    role("back", "support", G(4.4, 0.0))])
routine("side-far-runner", "side", "A far-side runner times his run to the far post.", [
    role("far-runner", "run", A(0.35, -0.7), start=A(2.0, -1.2), delay=0.6),
    role("near-post", "receive", A(0.3, 0.7)),
    role("edge", "receive", A(1.3, 0.0)),
    role("back", "support", G(6.0, -1.0))])
routine("side-screen-lane", "side", "Two screens open a flat lane to the near post.", [
    role("near-post", "receive", A(0.35, 0.5)),
    role("screen-a", "screen", B(1.2, -0.6)),
    role("screen-b", "screen", A(1.2, 0.8)),
    role("back", "support", G(4.3, -0.5))])
routine("side-decoy-run", "side", "A decoy runs to the near post; the pass goes to the penalty spot.", [
    role("spot", "receive", A(0.9, -0.1)),
    role("decoy", "decoy", A(0.3, 0.8), start=A(1.6, 0.4), delay=0.1),
    role("far-post", "receive", A(0.35, -0.9)),
    role("back", "support", G(4.3, 0.6))])
routine("side-deep-support", "side", "Safe option back, then build; two receivers in the area.", [
    role("deep", "receive", B(-1.2, -1.0)),
    role("near-post", "receive", A(0.35, 0.7)),
    role("far-post", "receive", A(0.35, -0.7)),
    role("back", "support", G(4.4, -1.0))])
routine("side-double-runner", "side", "Two runners cross at the edge of the area.", [
    role("runner-a", "run", A(0.5, 0.6), start=A(1.6, -0.4), delay=0.3),
    role("runner-b", "run", A(0.5, -0.6), start=A(1.6, 0.5), delay=0.3),
    role("edge", "receive", A(1.5, 0.0)),
    role("back", "support", G(6.0, -1.2))])
routine("side-direct-shot", "side", "Direct shot if the keeper leaves the near post; rebound positions.", [
    role("rebound-near", "receive", A(0.35, 0.5)),
    role("rebound-far", "receive", A(0.35, -0.6)),
    role("back", "support", G(4.3, 0.0))])

# ---- central free kicks (attacking half, middle) --------------------------------------------
routine("central-direct-shot", "central", "Shoot directly; two screens in the keeper's line of sight.", [
    role("screen-a", "screen", A(0.4, 0.3)),
    role("screen-b", "screen", A(0.4, -0.3)),
    role("rebound", "receive", A(0.5, -1.0)),
    role("back", "support", G(4.3, 0.0))])
routine("central-square-left", "central", "Square pass to the ball's side for a shot.", [
    role("square", "receive", B(0.3, 1.2)),
    role("box-a", "receive", A(0.4, 0.6)),
    role("box-b", "receive", A(0.4, -0.6)),
    role("back", "support", G(6.0, 0.0))])
routine("central-square-right", "central", "Square pass away from the ball's side for a shot.", [
    role("square", "receive", B(0.3, -1.2)),
    role("box-a", "receive", A(0.4, 0.6)),
    role("box-b", "receive", A(0.4, -0.6)),
    role("back", "support", G(6.0, 0.0))])
routine("central-through-ball", "central", "Through ball between defenders to a runner.", [
    role("runner", "run", A(0.4, 0.0), start=A(1.8, 0.8), delay=0.3),
    role("wide-a", "receive", A(1.0, 1.4)),
    role("wide-b", "receive", A(1.0, -1.4)),
    role("back", "support", G(6.0, 0.0))])
routine("central-lob-over-wall", "central", "Lob over the wall to a runner behind it.", [
    role("behind-wall", "run", A(0.3, -0.3), start=A(1.5, -0.6), delay=0.4),
    role("decoy", "decoy", A(0.3, 0.7), start=A(1.4, 0.7)),
    role("edge", "receive", A(1.2, 0.0)),
    role("back", "support", G(4.4, 0.0))])
routine("central-wide-left", "central", "Pass wide to the ball's side wing.", [
    role("wing", "receive", A(0.6, 2.0)),
    role("box", "run", A(0.4, 0.2), start=A(1.6, 0.2), delay=0.5),
    role("far-post", "receive", A(0.4, -0.8)),
    role("back", "support", G(6.0, 0.0))])
routine("central-wide-right", "central", "Pass wide to the far wing.", [
    role("wing", "receive", A(0.6, -2.0)),
    role("box", "run", A(0.4, -0.2), start=A(1.6, -0.2), delay=0.5),
    role("near-post", "receive", A(0.4, 0.8)),
    role("back", "support", G(6.0, 0.0))])
routine("central-layoff", "central", "Lay-off: short ball to a robot behind for the shot.", [
    role("layoff", "receive", B(-0.8, 0.6)),
    role("screen", "screen", A(0.5, 0.0)),
    role("box", "receive", A(0.4, -0.8)),
    role("back", "support", B(-2.0, -0.6))])
routine("central-double-screen", "central", "Double screen for the receiver at the area's edge.", [
    role("edge", "run", A(0.5, 0.5), start=A(1.6, -0.2), delay=0.4),
    role("screen-a", "screen", A(1.0, 0.2)),
    role("screen-b", "screen", A(1.0, 0.9)),
    role("back", "support", G(4.4, -0.5))])
routine("central-decoy-shot", "central", "A decoy steps over the ball's line; then shot or pass.", [
    role("decoy", "decoy", B(0.9, 0.7), start=B(0.0, 0.8)),
    role("box-a", "receive", A(0.4, 0.7)),
    role("box-b", "receive", A(0.4, -0.7)),
    role("back", "support", G(6.0, 0.0))])
routine("central-runner-pair", "central", "Two runners into both channels.", [
    role("channel-a", "run", A(0.4, 0.9), start=A(1.8, 0.3), delay=0.3),
    role("channel-b", "run", A(0.4, -0.9), start=A(1.8, -0.3), delay=0.3),
    role("edge", "receive", A(1.6, 0.0)),
    role("back", "support", G(6.0, 0.0))])
routine("central-chip-far", "central", "Chip to the far corner of the area.", [
    role("far", "receive", A(0.3, -1.4)),
    role("near", "receive", A(0.3, 1.3)),
    role("edge", "decoy", A(1.0, 0.0), start=A(1.6, 0.5)),
    role("back", "support", G(4.3, 0.0))])
routine("central-quick-short", "central", "Quick short pass before the wall is set.", [
    role("short", "receive", B(0.6, 0.7)),
    role("box", "receive", A(0.5, 0.0)),
    role("wide", "receive", A(1.0, -1.6)),
    role("back", "support", G(6.0, 0.0))])
routine("central-overload", "central", "Overload the ball's side of the area.", [
    role("near-a", "receive", A(0.3, 1.0)),
    role("near-b", "receive", A(1.0, 1.3)),
    role("near-c", "run", A(0.35, 0.3), start=A(1.5, 0.6), delay=0.3),
    role("back", "support", G(6.0, -0.5))])
routine("central-patient", "central", "Wait for the full formation, then choose.", [
    role("late-a", "run", A(0.4, 0.6), start=A(2.2, 1.0), delay=0.8),
    role("late-b", "run", A(0.4, -0.6), start=A(2.2, -1.0), delay=0.8),
    role("edge", "receive", A(1.4, 0.0)),
    role("back", "support", G(6.0, 0.0))])

# ---- own-half free kicks ---------------------------------------------------------------------
routine("own-long-left", "own-half", "Long ball down the ball's side to the forward.", [
    role("forward", "receive", G(2.5, 1.2)),
    role("midfield", "receive", B(2.0, -0.6)),
    role("safe", "receive", B(0.3, -1.4)),
    role("back", "support", G(6.0, -0.3))])
routine("own-long-right", "own-half", "Long diagonal to the far-side forward.", [
    role("forward", "receive", G(2.5, -1.2)),
    role("midfield", "receive", B(2.0, -1.2)),
    role("safe", "receive", B(0.3, -1.4)),
    role("back", "support", G(6.0, -0.3))])
routine("own-short-build", "own-half", "Short pass to a nearby teammate to build up.", [
    role("short-a", "receive", B(1.0, -0.8)),
    role("short-b", "receive", B(-0.3, -1.3)),
    role("forward", "receive", G(3.0, 0.0)),
    role("back", "support", G(6.0, -0.5))])
routine("own-switch", "own-half", "Switch the play to the far side.", [
    role("far-wing", "receive", B(1.0, -2.2)),
    role("middle", "receive", B(1.5, -1.0)),
    role("forward", "run", G(3.0, -0.5), start=G(4.0, 0.0), delay=0.4),
    role("back", "support", G(6.0, -0.6))])
routine("own-chip-forward", "own-half", "Chip over the first line to the forward.", [
    role("forward", "receive", B(3.2, -0.6)),
    role("support", "receive", B(1.0, -1.2)),
    role("decoy", "decoy", B(2.0, -1.6), start=B(1.0, -1.6)),
    role("back", "support", G(6.0, -0.5))])
routine("own-wing-run", "own-half", "Winger runs down the line, ball into space ahead of him.", [
    role("winger", "run", B(2.8, -0.3), start=B(1.0, -0.4), delay=0.3),
    role("middle", "receive", B(1.5, -1.4)),
    role("safe", "receive", B(0.3, -1.4)),
    role("back", "support", G(6.0, -0.4))])
routine("own-central-outlet", "own-half", "Outlet pass to the central midfielder.", [
    role("mid", "receive", B(1.6, -1.0)),
    role("forward", "receive", G(3.2, 0.4)),
    role("wide", "receive", B(0.6, -2.0)),
    role("back", "support", G(6.0, -0.5))])
routine("own-decoy-long", "own-half", "A decoy comes short; the long ball goes to the forward behind.", [
    role("forward", "run", G(2.6, 0.0), start=G(3.6, 0.6), delay=0.5),
    role("decoy", "decoy", B(0.8, -0.6), start=B(2.0, -0.6)),
    role("wide", "receive", B(1.2, -2.0)),
    role("back", "support", G(6.0, -0.4))])
routine("own-triangle", "own-half", "Triangle of short options, low risk.", [
    role("tri-a", "receive", B(0.9, -0.6)),
    role("tri-b", "receive", B(0.0, -1.4)),
    role("tri-c", "receive", B(1.8, -1.6)),
    role("back", "support", G(6.0, -0.8))])
routine("own-two-forwards", "own-half", "Two forwards split; pass to the freer one.", [
    role("forward-a", "receive", G(2.8, 1.0)),
    role("forward-b", "receive", G(2.8, -1.0)),
    role("mid", "receive", B(1.2, -1.0)),
    role("back", "support", G(6.0, -0.4))])
routine("own-lob-midfield", "own-half", "Lob over the blocker to midfield.", [
    role("mid", "receive", B(2.4, -1.0)),
    role("short", "receive", B(0.7, -0.7)),
    role("forward", "receive", G(3.4, -0.3)),
    role("back", "support", G(6.0, -0.4))])
routine("own-overlap", "own-half", "Overlapping run on the ball's side.", [
    role("overlap", "run", B(2.2, -0.5), start=B(-0.6, -0.8), delay=0.4),
    role("inside", "receive", B(1.0, -1.4)),
    role("forward", "receive", G(3.2, 0.0)),
    role("back", "support", G(6.0, -0.6))])
routine("own-deep-safe", "own-half", "Keep the ball: the safest pass to a deep teammate.", [
    role("deep", "receive", B(-0.4, -1.5)),
    role("side", "receive", B(0.5, -1.2)),
    role("forward", "receive", G(3.5, 0.0)),
    role("back", "support", G(6.0, -0.3))])
routine("own-diagonal-runner", "own-half", "Diagonal runner from the far side.", [
    role("diagonal", "run", B(2.5, -1.0), start=B(1.5, -2.2), delay=0.4),
    role("short", "receive", B(0.8, -0.6)),
    role("forward", "receive", G(3.0, 0.8)),
    role("back", "support", G(6.0, -0.4))])
routine("own-quick-forward", "own-half", "Quick ball forward before the defence sets.", [
    role("forward", "receive", B(2.6, -0.4)),
    role("wide", "receive", B(1.4, -1.8)),
    role("short", "receive", B(0.6, -0.8)),
    role("back", "support", G(6.0, -0.5))])

assert len(R) == 60, len(R)
print(json.dumps({"version": 1, "routines": R}, indent=1))
