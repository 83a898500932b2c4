//! Task-map plugins (filled by the task-map issue).
