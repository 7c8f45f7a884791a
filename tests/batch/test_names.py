"""Folder names: stems without log suffixes, distinct for repeated file names."""

from romap.batch.names import folder_names, log_stem


def test_stems_drop_log_suffixes_and_unsafe_characters() -> None:
    assert log_stem("/a/fr101.carmen.log.gz") == "fr101"
    assert log_stem("x/run 1.bag") == "run_1"
    assert log_stem("rosbag2_2024") == "rosbag2_2024"
    assert log_stem(".log") == "log"


def test_repeated_names_get_numbers_in_order() -> None:
    logs = ["a/scans.log.gz", "b/scans.log.gz", "c/other.log", "d/SCANS.log"]
    assert folder_names(logs) == ["scans", "scans-2", "other", "SCANS-3"]
