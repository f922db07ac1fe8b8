//! Diagnostics: what went wrong, where, and how to fix it; rendered for people or as JSON.

use crate::code::Code;
use crate::source::{FileId, SourceMap};
use crate::span::Span;
use codespan_reporting::diagnostic as cs;
use codespan_reporting::files::SimpleFiles;
use codespan_reporting::term;

/// How serious a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Severity {
    /// The program is rejected.
    Error,
    /// The program is accepted, but something looks wrong.
    Warning,
}

impl Severity {
    /// `"error"` or `"warning"`.
    #[must_use]
    pub(crate) fn as_str(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }
}

/// One message about a place in a source file.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// The stable code.
    pub code: Code,
    /// Error or warning.
    pub severity: Severity,
    /// The file the span is in.
    pub file: FileId,
    /// The offending text.
    pub span: Span,
    /// What is wrong, in the user's words.
    pub message: String,
    /// A short label under the caret.
    pub label: Option<String>,
    /// How to fix it, where that helps.
    pub hint: Option<String>,
    /// Other places that explain the error (a previous declaration...).
    pub related: Vec<(FileId, Span, String)>,
}

impl Diagnostic {
    /// An error with a code, a place and a message.
    #[must_use]
    pub fn error(code: Code, file: FileId, span: Span, message: impl Into<String>) -> Self {
        Diagnostic {
            code,
            severity: Severity::Error,
            file,
            span,
            message: message.into(),
            label: None,
            hint: None,
            related: Vec::new(),
        }
    }

    /// Adds a label under the caret.
    #[must_use]
    pub(crate) fn with_label(mut self, label: impl Into<String>) -> Self {
        self.label = Some(label.into());
        self
    }

    /// Adds a hint.
    #[must_use]
    pub fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }

    /// Renders the diagnostic as a person reads it: `file:line:col`, the source line, a caret
    /// under the span, the message and the hint; with ANSI colour when `color` is true.
    #[must_use]
    pub fn render(&self, sources: &SourceMap, color: bool) -> String {
        let mut files = SimpleFiles::new();
        for f in sources.files() {
            files.add(f.path.clone(), f.text.clone());
        }
        let mut labels = vec![
            cs::Label::primary(self.file, self.span.start..self.span.end)
                .with_message(self.label.clone().unwrap_or_default()),
        ];
        for (file, span, note) in &self.related {
            labels.push(cs::Label::secondary(*file, span.start..span.end).with_message(note));
        }
        let severity = match self.severity {
            Severity::Error => cs::Severity::Error,
            Severity::Warning => cs::Severity::Warning,
        };
        let diagnostic = cs::Diagnostic::new(severity)
            .with_code(self.code.as_str())
            .with_message(&self.message)
            .with_labels(labels)
            .with_notes(self.hint.iter().map(|h| format!("hint: {h}")).collect());
        let config = term::Config::default();
        if color {
            let mut buffer = term::termcolor::Buffer::ansi();
            let styles = term::Styles::default();
            let mut writer = term::StylesWriter::new(&mut buffer, &styles);
            if term::emit_to_write_style(&mut writer, &config, &files, &diagnostic).is_ok() {
                return String::from_utf8_lossy(buffer.as_slice()).into_owned();
            }
        }
        term::emit_into_string(&config, &files, &diagnostic).unwrap_or_else(|_| {
            let file = sources.get(self.file);
            let (line, col) = file.line_col(self.span.start);
            format!(
                "{}:{line}:{col}: {}: {}\n",
                file.path,
                self.severity.as_str(),
                self.message
            )
        })
    }

    /// The diagnostic as one JSON object for editors: file, line, column, span, code,
    /// severity, message, hint.
    #[must_use]
    pub fn to_json(&self, sources: &SourceMap) -> serde_json::Value {
        let file = sources.get(self.file);
        let (line, column) = file.line_col(self.span.start);
        let (end_line, end_column) = file.line_col(self.span.end);
        serde_json::json!({
            "file": file.path,
            "line": line,
            "column": column,
            "end_line": end_line,
            "end_column": end_column,
            "span": { "start": self.span.start, "end": self.span.end },
            "code": self.code.as_str(),
            "severity": self.severity.as_str(),
            "message": self.message,
            "hint": self.hint,
        })
    }
}

/// Sorts diagnostics by file, then position, then code, and drops exact repeats.
pub fn sort(diags: &mut Vec<Diagnostic>) {
    diags.sort_by(|a, b| {
        (a.file, a.span.start, a.span.end, a.code).cmp(&(b.file, b.span.start, b.span.end, b.code))
    });
    diags.dedup_by(|a, b| a.file == b.file && a.span == b.span && a.message == b.message);
}
