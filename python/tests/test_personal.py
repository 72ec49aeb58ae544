"""proxemics.personal: the memory's calls, and its file shared with the C++ library."""

import math
import os

import numpy as np
import pytest

import proxemics
from proxemics import personal, social

from conftest import floats, reference

ROBOT = (0.5, 0.5)


def ann(**kw):
    args = dict(facing=2.0, gender="female", relationship=0.3, id="ann")
    args.update(kw)
    return social.Person((3.0, 2.5), **args)


def trained_memory():
    memory = personal.Memory(seed=5)
    bob = social.Person((1.0, 4.0), facing=-0.5, relationship=0.9, id="bob")
    for k in range(12):
        memory.propose(ann(), ROBOT)
        kind = k % 3
        if kind == 0:
            memory.feedback("ann", reward=0.25 * (k % 4) - 0.3)
        elif kind == 1:
            memory.feedback("ann", acceptable=k % 2 == 0)
        else:
            memory.feedback("ann", reacted_at=0.8)
        memory.propose(bob, ROBOT)
        memory.feedback("bob", acceptable=True)
    return memory


def test_propose_and_the_three_feedback_kinds():
    memory = personal.Memory()
    p = memory.propose(ann(), ROBOT)
    assert tuple(p.means) == (0.0, 0.5, 1.0) and p.trial == 0
    assert p.approach_distance > 0 and p.sigma_si > 0
    assert memory.pending("ann").state == p.state
    assert memory.propose(ann(), ROBOT).state == p.state  # pending: the same means
    memory.feedback("ann", reward=0.5)
    assert memory.pending("ann") is None
    memory.propose(ann(), ROBOT)
    memory.feedback("ann", acceptable=False)
    memory.propose(ann(), ROBOT)
    memory.feedback("ann", reacted_at=1.1)
    assert "ann" in memory and memory.contains("ann") and len(memory) == 1
    assert memory.ids == ["ann"]
    memory.propose(ann(), ROBOT)
    memory.withdraw("ann")
    assert memory.pending("ann") is None
    assert isinstance(memory.best_means("ann"), proxemics.fuzzy.RelationshipMeans)
    assert tuple(memory.best_means("nobody")) == (0.0, 0.5, 1.0)


def test_feedback_refusals():
    memory = personal.Memory()
    with pytest.raises(proxemics.NotFoundError, match="unknown person 'ann'"):
        memory.feedback("ann", acceptable=True)
    memory.propose(ann(), ROBOT)
    memory.feedback("ann", acceptable=True)
    with pytest.raises(proxemics.StateError, match="without a pending proposal"):
        memory.feedback("ann", acceptable=True)
    memory.propose(ann(), ROBOT)
    with pytest.raises(proxemics.InputError, match="must be finite"):
        memory.feedback("ann", reward=math.nan)
    with pytest.raises(ValueError, match="reaction distance"):
        memory.feedback("ann", reacted_at=-1.0)
    with pytest.raises(TypeError):
        memory.feedback("ann", acceptable="yes")
    with pytest.raises(TypeError):
        memory.feedback("ann", reward="much")
    with pytest.raises(proxemics.InputError, match="exactly one"):
        memory.feedback("ann", reward=1.0, acceptable=True)
    with pytest.raises(proxemics.InputError, match="empty person id"):
        memory.propose(ann(id=""), ROBOT)
    with pytest.raises(proxemics.InputError, match="relationship"):
        memory.propose(ann(relationship=1.5), ROBOT)
    with pytest.raises(proxemics.InputError, match="reaction_scale"):
        personal.MemoryParameters(reaction_scale=0.0)


def test_memory_learns_what_it_is_told():
    # Every answer says "too close" at 2 m: the proposed approach distance must grow.
    memory = personal.Memory(seed=2)
    first = memory.propose(ann(), ROBOT).approach_distance
    for _ in range(40):
        memory.propose(ann(), ROBOT)
        memory.feedback("ann", reacted_at=2.0)
    memory.propose(ann(), ROBOT)
    memory.withdraw("ann")
    best = social.SocialField([ann()], memory.parameters.field, ROBOT, lateral_spread=memory)
    assert best.level_set_distance(0, memory.parameters.approach_angle,
                                   memory.parameters.private_level) > first


def test_saved_in_python_loaded_in_cpp_and_back(tmp_path):
    memory = trained_memory()
    saved = str(tmp_path / "python.json")
    memory.save(saved)
    # C++: load, one proposal for ann seen from elsewhere, a reward, save.
    cpp_out = str(tmp_path / "cpp.json")
    lines = reference("memory", ["ann", 3.0, 2.5, 2.0, 1, 0.3, 1.5, 0.2, -0.4], saved, cpp_out)
    cpp_proposal = floats(lines[:5])
    # Python: the same on its own loaded copy.
    again = personal.Memory.load(saved)
    assert again.ids == memory.ids == ["ann", "bob"]
    p = again.propose(ann(), (1.5, 0.2))
    again.feedback("ann", reward=-0.4)
    py_out = str(tmp_path / "py.json")
    again.save(py_out)
    assert list(cpp_proposal) == [*p.means, p.sigma_si, p.approach_distance]
    assert int(lines[5][0]) == p.state
    with open(cpp_out, "rb") as a, open(py_out, "rb") as b:
        assert a.read() == b.read()  # the same memory, byte for byte
    back = personal.Memory.load(cpp_out)
    assert tuple(back.best_means("ann")) == tuple(again.best_means("ann"))


def test_corrupt_and_missing_files(tmp_path):
    path = tmp_path / "memory.json"
    trained_memory().save(str(path))
    text = path.read_bytes()
    path.write_bytes(text[: len(text) // 2])
    with pytest.raises(proxemics.FileError, match="memory.json"):
        personal.Memory.load(str(path))
    assert path.read_bytes() == text[: len(text) // 2]  # refused and left untouched
    path.write_bytes(text.replace(b'"answers"', b'"answerz"', 1))
    with pytest.raises(OSError, match="answers"):
        personal.Memory.load(str(path))
    with pytest.raises(proxemics.FileError):
        personal.Memory.load(str(tmp_path / "missing.json"))
    with pytest.raises(proxemics.FileError, match="no_such_dir"):
        trained_memory().save(str(tmp_path / "no_such_dir" / "m.json"))
    # nothing but the file and its advisory lock file (docs/formats.md: the lock stays beside it)
    assert sorted(os.listdir(tmp_path)) == ["memory.json", "memory.json.lock"]


def test_memory_parameters_change_the_proposal():
    base = personal.Memory().propose(ann(), ROBOT)
    changed = {
        "private_level": personal.MemoryParameters(private_level=0.3),
        "approach_angle": personal.MemoryParameters(approach_angle=1.2),
        "field": personal.MemoryParameters(field=social.FieldParameters(sigma_f0=0.8)),
        "initial": personal.MemoryParameters(initial=(0.1, 0.5, 0.9)),
        "grid_step": personal.MemoryParameters(grid_step=0.25, initial=(0.0, 0.5, 1.0)),
    }
    for name, parameters in changed.items():
        p = personal.Memory(parameters).propose(ann(), ROBOT)
        assert (p.approach_distance, p.state) != (base.approach_distance, base.state), name

def test_reaction_scale_changes_what_is_learned(tmp_path):
    # reaction_scale: the same reaction scores a different reward for the average-reward tables
    # (the band posterior, which chooses the proposals after a reaction, does not use it), so the
    # memories' learned rewards part ways.
    learned = []
    for scale in (0.1, 5.0):
        memory = personal.Memory(personal.MemoryParameters(reaction_scale=scale), seed=4)
        for _ in range(15):
            memory.propose(ann(), ROBOT)
            memory.feedback("ann", reacted_at=0.5)
        path = tmp_path / f"m{scale}.json"
        memory.save(str(path))
        text = path.read_text()
        learned.append(text[text.index('"people"'):])
    assert learned[0] != learned[1]


def test_trial_bound_feedback():
    memory = personal.Memory()
    first = memory.propose(ann(), ROBOT)
    assert memory.feedback("ann", acceptable=True, trial=first.trial + 1) == \
        personal.FeedbackStatus.other_trial
    assert memory.pending("ann") is not None  # nothing learned
    assert memory.feedback("ann", acceptable=True, trial=first.trial) == \
        personal.FeedbackStatus.learned
    assert memory.feedback("ann", acceptable=True, trial=first.trial) == \
        personal.FeedbackStatus.no_pending_trial  # a late, repeated answer
    assert memory.feedback("bob", reward=1.0, trial=0) == personal.FeedbackStatus.unknown_person
    second = memory.propose(ann(), ROBOT)
    assert second.trial > first.trial
    memory.withdraw("ann")
    third = memory.propose(ann(), ROBOT)
    assert third.trial > second.trial  # a withdrawn trial's number is not given again
    assert memory.feedback("ann", reacted_at=1.0, trial=second.trial) == \
        personal.FeedbackStatus.other_trial
    with pytest.raises(proxemics.InputError, match="must be finite"):
        memory.feedback("ann", reward=math.nan, trial=third.trial)
    assert personal.FeedbackStatus.other_trial.name == "other_trial"


def test_ids_erase_forget_and_last_seen(tmp_path):
    memory = personal.Memory()
    for k, name in enumerate(["cy", "ann", "bob"]):
        memory.propose(ann(id=name), ROBOT, time=10.0 * k)
    assert memory.ids == ["ann", "bob", "cy"]
    assert memory.last_seen("ann") == 10.0 and memory.last_seen("nobody") is None
    assert memory.erase("cy") and not memory.erase("cy")
    assert "cy" not in memory and len(memory) == 2
    memory.propose(ann(id="bob"), ROBOT, time=30.0)
    assert memory.forget_unseen_since(25.0) == 1  # ann, last seen at 10
    assert memory.ids == ["bob"]
    with pytest.raises(proxemics.InputError, match="NaN"):
        memory.forget_unseen_since(math.nan)
    with pytest.raises(proxemics.InputError, match="time must be finite"):
        memory.propose(ann(), ROBOT, time=math.inf)
    path = str(tmp_path / "m.json")
    memory.save(path)
    assert personal.Memory.load(path).ids == ["bob"]


def test_last_seen_survives_save_and_load(tmp_path):
    memory = personal.Memory()
    memory.propose(ann(), ROBOT, time=30.0)
    path = str(tmp_path / "m.json")
    memory.save(path)
    assert personal.Memory.load(path).last_seen("ann") == 30.0


def test_gender_spellings():
    for text in ("female", "Fe", "f", "FEMALE"):
        assert social.Person(gender=text).gender == social.Gender.female
    for text in ("male", "M", "m"):
        assert social.Person(gender=text).gender == social.Gender.male
    with pytest.raises(TypeError):
        social.Person(gender=1)


def test_load_if_exists_tells_missing_from_unreadable(tmp_path):
    assert personal.Memory.load_if_exists(str(tmp_path / "none.json")) is None
    path = tmp_path / "m.json"
    memory = personal.Memory()
    memory.propose(ann(), ROBOT)
    memory.save(str(path))
    assert personal.Memory.load_if_exists(str(path)).ids == ["ann"]
    path.write_text("{ not json")
    with pytest.raises(proxemics.FileError, match="m.json"):
        personal.Memory.load_if_exists(str(path))
    assert path.read_text() == "{ not json"
