"""run.tensorboard's event file, read back as TensorBoard reads it: the records' framing and
CRC-32C by a reader written here from the format's description, the Event protocol buffers
by Google's protobuf runtime (Debian's python3-protobuf) from the field numbers of
TensorFlow's event.proto and summary.proto. No TensorBoard server is run here."""
import math
import struct
import time

import pytest
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

from conftest import SOURCE, read_csv, read_json, vnhost

EVENT_FILE = "events.out.tfevents.vnhost"


def crc32c(data):
    """CRC-32C (Castagnoli), bit by bit: reflected polynomial 0x82F63B78, all-ones in and out."""
    crc = 0xFFFFFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ (0x82F63B78 if crc & 1 else 0)
    return crc ^ 0xFFFFFFFF


def masked(crc):
    return (((crc >> 15) | (crc << 17)) + 0xA282EAD8) & 0xFFFFFFFF


def test_the_crc_is_castagnolis():
    # The check value of CRC-32C (RFC 3720, B.4), and the iSCSI test vector of 32 zero bytes.
    assert crc32c(b"123456789") == 0xE3069283
    assert crc32c(bytes(32)) == 0x8A9136AA


def event_class():
    """Event, Summary and Summary.Value with TensorFlow's field numbers and types."""
    f = descriptor_pb2.FileDescriptorProto(name="vn_test_event.proto", package="vn_test", syntax="proto3")
    T = descriptor_pb2.FieldDescriptorProto
    value = descriptor_pb2.DescriptorProto(name="Value")
    value.field.add(name="tag", number=1, type=T.TYPE_STRING, label=T.LABEL_OPTIONAL)
    value.field.add(name="simple_value", number=2, type=T.TYPE_FLOAT, label=T.LABEL_OPTIONAL)
    summary = f.message_type.add(name="Summary")
    summary.nested_type.append(value)
    summary.field.add(name="value", number=1, type=T.TYPE_MESSAGE, label=T.LABEL_REPEATED,
                      type_name=".vn_test.Summary.Value")
    event = f.message_type.add(name="Event")
    event.field.add(name="wall_time", number=1, type=T.TYPE_DOUBLE, label=T.LABEL_OPTIONAL)
    event.field.add(name="step", number=2, type=T.TYPE_INT64, label=T.LABEL_OPTIONAL)
    event.field.add(name="file_version", number=3, type=T.TYPE_STRING, label=T.LABEL_OPTIONAL, oneof_index=0)
    event.field.add(name="summary", number=5, type=T.TYPE_MESSAGE, label=T.LABEL_OPTIONAL,
                    type_name=".vn_test.Summary", oneof_index=0)
    event.oneof_decl.add(name="what")
    pool = descriptor_pool.DescriptorPool()
    pool.Add(f)
    descriptor = pool.FindMessageTypeByName("vn_test.Event")
    if hasattr(message_factory, "GetMessageClass"):
        return message_factory.GetMessageClass(descriptor)
    return message_factory.MessageFactory(pool).GetPrototype(descriptor)


def read_events(path):
    """The events of a file, each record's framing and both CRCs checked."""
    Event = event_class()
    data = path.read_bytes()
    events, at = [], 0
    while at < len(data):
        header = data[at:at + 8]
        (length,) = struct.unpack("<Q", header)
        (length_crc,) = struct.unpack("<I", data[at + 8:at + 12])
        assert length_crc == masked(crc32c(header)), f"the length's CRC at byte {at}"
        body = data[at + 12:at + 12 + length]
        assert len(body) == length, f"a record cut short at byte {at}"
        (body_crc,) = struct.unpack("<I", data[at + 12 + length:at + 16 + length])
        assert body_crc == masked(crc32c(body)), f"the data's CRC at byte {at}"
        event = Event()
        event.ParseFromString(body)
        events.append(event)
        at += 16 + length
    return events


def scalars_by_step(events):
    """{tag: {step: value}}, every tag's steps distinct."""
    out = {}
    for e in events:
        for v in e.summary.value:
            steps = out.setdefault(v.tag, {})
            assert e.step not in steps, f"{v.tag} twice at step {e.step}"
            steps[e.step] = v.simple_value
    return out


def f32(x):
    return struct.unpack("<f", struct.pack("<f", float(x)))[0]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("tb") / "run"
    started = time.time()
    done = vnhost("run", SOURCE / "configs/pendulum_td3.yaml", "--set", "run.episodes=6",
                  "--set", "run.max_steps=50", "--set", "run.learn_start=60", "--set", "run.eval_every=3",
                  "--set", "run.eval_episodes=2", "--set", "run.tensorboard=true", "--out", folder)
    assert EVENT_FILE in done.stdout.splitlines()[-1]
    return folder, read_events(folder / EVENT_FILE), started


def test_the_file_opens_with_its_version_and_every_event_has_a_time_of_this_run(run):
    folder, events, started = run
    assert events[0].file_version == "brain.Event:2" and events[0].step == 0
    times = [e.wall_time for e in events]
    assert started - 1 <= times[0] and times == sorted(times) and times[-1] <= time.time() + 1


def test_each_episode_is_its_row_of_episodes_csv_and_learn_csv_at_its_step(run):
    folder, events, _ = run
    tags = scalars_by_step(events)
    rows = read_csv(folder / "episodes.csv")
    learn = read_csv(folder / "learn.csv")
    assert len(rows) == 6
    step = 0
    for row, stats in zip(rows, learn):
        step += int(row["steps"])
        assert stats["step"] == str(step)
        assert tags["episode/return"][step] == f32(row["return"])
        assert tags["episode/discounted_return"][step] == f32(row["discounted_return"])
        assert tags["episode/steps"][step] == int(row["steps"])
        assert tags["episode/epsilon"][step] == f32(row["epsilon"])
        assert tags["reward/env_reward"][step] == f32(row["r_env_reward"])
        for stat in [c for c in stats if c not in ("episode", "step")]:
            if stats[stat] == "":
                assert step not in tags.get("learn/" + stat, {}), f"learn/{stat} where the agent did not learn"
            else:
                assert tags["learn/" + stat][step] == f32(stats[stat])
    # learning starts at step 60, in the second of the 50-step episodes
    assert sorted(tags["learn/critic_loss"]) == [100, 150, 200, 250, 300]
    assert len(tags["episode/return"]) == 6
    # Pendulum publishes neither reached nor collided: no outcome tags.
    assert not any(t.endswith(("success", "collided", "success_rate", "collision_rate")) for t in tags)


def test_evaluations_are_their_rows_and_the_last_one_is_the_summary(run):
    folder, events, _ = run
    tags = scalars_by_step(events)
    evals = read_csv(folder / "eval_during_training.csv")
    assert [int(r["step"]) for r in evals] == [150, 300]
    for r in evals:
        assert tags["eval/return_mean"][int(r["step"])] == f32(r["return_mean"])
        assert tags["eval/return_std"][int(r["step"])] == f32(r["return_std"])
    summary = read_json(folder / "summary.json")
    assert tags["final_eval/return_mean"] == {300: f32(summary["eval_return_mean"])}
    returns = [float(r["return"]) for r in read_csv(folder / "eval.csv")]
    std = math.sqrt(sum((x - sum(returns) / 2) ** 2 for x in returns) / 2)
    assert tags["final_eval/return_std"][300] == pytest.approx(std, rel=1e-6)
