//! The Parquet form of a result table (feature `parquet`), through the `parquet` crate's
//! low-level column writer and its record reader.
//!
//! One flat schema: `case` INT64, the names (configuration, terrain) UTF-8 strings, the varied
//! fields and the speed DOUBLE, all required; the metrics DOUBLE and `error` a UTF-8 string,
//! optional (null for a failed case's metrics and a successful case's error). Numbers are
//! stored exactly. The identity, the run line, the row count and the SHA-256 of the content
//! ([`SweepTable::digest`]) are in the key-value metadata; reading checks the last two.

use super::{Cell, FileFormat, Identity, Kind, ResultsError, Row, SweepTable, checked_spec, column_kinds};
use parquet::basic::{LogicalType, Repetition, Type as PhysicalType};
use parquet::data_type::{ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::errors::ParquetError;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::reader::FileReader;
use parquet::file::serialized_reader::SerializedFileReader;
use parquet::file::writer::SerializedFileWriter;
use parquet::record::Field;
use parquet::schema::types::Type;
use std::path::Path;
use std::sync::Arc;

/// Rows per row group: large enough for efficient columns, small enough to bound a reader's
/// memory per group.
const ROW_GROUP: usize = 65_536;

const CASES: &str = "trackride.sweep.cases";
const SHARDS: &str = "trackride.sweep.shards";
const SHARD: &str = "trackride.sweep.shard";
const SPEC: &str = "trackride.sweep.spec";
const RUN: &str = "trackride.sweep.run";
const ROWS: &str = "trackride.sweep.rows";
const SHA256: &str = "trackride.sweep.sha256";

fn failure(e: ParquetError) -> ResultsError {
    ResultsError::Encode { message: format!("cannot encode Parquet: {e}") }
}

fn internal(column: &str) -> ResultsError {
    ResultsError::Encode { message: format!("internal error: column {column} holds a value of the wrong kind") }
}

/// Physical type, logical type and repetition of a column of `kind`.
fn layout(kind: Kind) -> (PhysicalType, Option<LogicalType>, Repetition) {
    match kind {
        Kind::Case => (PhysicalType::INT64, None, Repetition::REQUIRED),
        Kind::Label => (PhysicalType::BYTE_ARRAY, Some(LogicalType::String), Repetition::REQUIRED),
        Kind::Parameter => (PhysicalType::DOUBLE, None, Repetition::REQUIRED),
        Kind::Metric => (PhysicalType::DOUBLE, None, Repetition::OPTIONAL),
        Kind::Error => (PhysicalType::BYTE_ARRAY, Some(LogicalType::String), Repetition::OPTIONAL),
    }
}

fn column_type(name: &str, kind: Kind) -> Result<Type, ParquetError> {
    let (physical, logical, repetition) = layout(kind);
    Type::primitive_type_builder(name, physical).with_repetition(repetition).with_logical_type(logical).build()
}

/// The key-value metadata of `table`: its identity, run line, row count and digest.
fn identity_metadata(table: &SweepTable) -> Vec<KeyValue> {
    let identity = &table.identity;
    let mut kv = vec![
        KeyValue::new(CASES.into(), identity.cases.to_string()),
        KeyValue::new(SHARDS.into(), identity.shards.to_string()),
        KeyValue::new(SHARD.into(), identity.shard.to_string()),
        KeyValue::new(SPEC.into(), identity.spec.clone()),
    ];
    if let Some(run) = &table.run {
        kv.push(KeyValue::new(RUN.into(), run.clone()));
    }
    kv.push(KeyValue::new(ROWS.into(), table.rows.len().to_string()));
    kv.push(KeyValue::new(SHA256.into(), table.digest()));
    kv
}

/// Encodes `table` as a Parquet file.
pub(super) fn to_parquet(table: &SweepTable) -> Result<Vec<u8>, ResultsError> {
    encode(table, Some(identity_metadata(table)))
}

/// `table` encoded with the metadata of `other`: a file whose content was changed after it was
/// written, for tests.
#[cfg(test)]
pub(super) fn encode_with_metadata_of(table: &SweepTable, other: &SweepTable) -> Result<Vec<u8>, ResultsError> {
    encode(table, Some(identity_metadata(other)))
}

fn encode(table: &SweepTable, metadata: Option<Vec<KeyValue>>) -> Result<Vec<u8>, ResultsError> {
    let fields = table
        .columns
        .iter()
        .map(|(name, kind)| column_type(name, *kind).map(Arc::new))
        .collect::<Result<Vec<_>, _>>()
        .map_err(failure)?;
    let schema = Arc::new(Type::group_type_builder("trackride_sweep").with_fields(fields).build().map_err(failure)?);
    let properties = Arc::new(WriterProperties::builder().set_key_value_metadata(metadata).build());
    let mut writer = SerializedFileWriter::new(Vec::new(), schema, properties).map_err(failure)?;
    for rows in table.rows.chunks(ROW_GROUP) {
        let mut group = writer.next_row_group().map_err(failure)?;
        for (c, (name, kind)) in table.columns.iter().enumerate() {
            let mut column = group.next_column().map_err(failure)?.ok_or_else(|| internal(name))?;
            let cells = rows.iter().map(|r| r.cells.get(c).unwrap_or(&Cell::Empty));
            match kind {
                Kind::Case => {
                    let values = cells
                        .map(|cell| match cell {
                            Cell::Index(i) => i64::try_from(*i).map_err(|_| internal(name)),
                            _ => Err(internal(name)),
                        })
                        .collect::<Result<Vec<_>, _>>()?;
                    column.typed::<Int64Type>().write_batch(&values, None, None).map_err(failure)?;
                }
                Kind::Parameter | Kind::Metric => {
                    let mut values = Vec::with_capacity(rows.len());
                    let mut defined = Vec::with_capacity(rows.len());
                    for cell in cells {
                        match cell {
                            Cell::Number(v) => {
                                values.push(*v);
                                defined.push(1);
                            }
                            Cell::Empty if *kind == Kind::Metric => defined.push(0),
                            _ => return Err(internal(name)),
                        }
                    }
                    let levels = (*kind == Kind::Metric).then_some(defined.as_slice());
                    column.typed::<DoubleType>().write_batch(&values, levels, None).map_err(failure)?;
                }
                Kind::Label | Kind::Error => {
                    let mut values = Vec::with_capacity(rows.len());
                    let mut defined = Vec::with_capacity(rows.len());
                    for cell in cells {
                        match cell {
                            Cell::Text(s) => {
                                values.push(ByteArray::from(s.as_str()));
                                defined.push(1);
                            }
                            Cell::Empty if *kind == Kind::Error => defined.push(0),
                            _ => return Err(internal(name)),
                        }
                    }
                    let levels = (*kind == Kind::Error).then_some(defined.as_slice());
                    column.typed::<ByteArrayType>().write_batch(&values, levels, None).map_err(failure)?;
                }
            }
            column.close().map_err(failure)?;
        }
        group.close().map_err(failure)?;
    }
    writer.into_inner().map_err(failure)
}

/// Decodes a Parquet result file; `file` names it in messages.
pub(super) fn from_parquet(data: Vec<u8>, file: &Path) -> Result<SweepTable, ResultsError> {
    let bad = |m: String| ResultsError::Invalid { message: format!("{}: {m}", file.display()) };
    let reader = SerializedFileReader::new(bytes::Bytes::from(data))
        .map_err(|e| bad(format!("not a readable Parquet file: {e}")))?;
    let meta = reader.metadata().file_metadata();
    let value = |key: &str| {
        meta.key_value_metadata().and_then(|kv| kv.iter().find(|e| e.key == key)).and_then(|e| e.value.clone())
    };
    let number = |key: &str| value(key).and_then(|v| v.parse::<usize>().ok());
    let (Some(cases), Some(shards), Some(shard), Some(spec)) =
        (number(CASES), number(SHARDS), number(SHARD), value(SPEC))
    else {
        return Err(bad(format!("not a trackride sweep file (no {CASES}, {SHARDS}, {SHARD} and {SPEC} metadata)")));
    };
    let schema = meta.schema_descr();
    let names: Vec<String> = schema.columns().iter().map(|c| c.name().to_string()).collect();
    let kinds = column_kinds(&names).ok_or_else(|| bad("not the columns of a trackride sweep".into()))?;
    for (column, kind) in schema.columns().iter().zip(&kinds) {
        let (physical, _, repetition) = layout(*kind);
        let flat = column.path().parts().len() == 1 && column.max_rep_level() == 0;
        let optional = column.max_def_level() == i16::from(repetition == Repetition::OPTIONAL);
        if !(flat && optional && column.physical_type() == physical) {
            return Err(bad(format!("column {} is not of the type a trackride sweep writes", column.name())));
        }
    }
    let mut rows = Vec::new();
    let iter = reader.get_row_iter(None).map_err(|e| bad(format!("cannot read the rows: {e}")))?;
    for (k, row) in iter.enumerate() {
        let at = k + 1;
        let row = row.map_err(|e| bad(format!("row {at}: {e}")))?;
        let cells = row
            .get_column_iter()
            .zip(&kinds)
            .map(|((name, field), kind)| {
                let cell = match (kind, field) {
                    (Kind::Case, Field::Long(v)) => usize::try_from(*v).ok().map(Cell::Index),
                    (Kind::Label | Kind::Error, Field::Str(s)) => Some(Cell::Text(s.clone())),
                    // NaN and infinities are never results.
                    (Kind::Parameter | Kind::Metric, Field::Double(v)) => v.is_finite().then_some(Cell::Number(*v)),
                    (Kind::Metric | Kind::Error, Field::Null) => Some(Cell::Empty),
                    _ => None,
                };
                cell.ok_or_else(|| bad(format!("row {at}: column {name}: unexpected value {field}")))
            })
            .collect::<Result<Vec<_>, _>>()?;
        if cells.len() != kinds.len() {
            return Err(bad(format!("row {at}: {} values, expected {}", cells.len(), kinds.len())));
        }
        rows.push(Row { at, cells });
    }
    let checked = checked_spec(&spec);
    let table = SweepTable {
        identity: Identity { cases, shards, shard, spec },
        columns: names.into_iter().zip(kinds).collect(),
        rows,
        source: FileFormat::Parquet,
        run: value(RUN),
    };
    table.check_rows(file)?;
    match (number(ROWS), value(SHA256)) {
        (Some(rows), Some(sha256)) => {
            if rows != table.rows.len() {
                return Err(bad(format!(
                    "{} rows, its metadata {ROWS} counts {rows}: rows were deleted or added after trackride wrote it",
                    table.rows.len()
                )));
            }
            if table.digest() != sha256 {
                return Err(bad(format!(
                    "the content does not match its metadata {SHA256}: the file was changed after trackride wrote it (a value edited, a cell emptied?); rerun the sweep or its shard"
                )));
            }
        }
        _ if checked => {
            return Err(bad(format!(
                "no {ROWS} and {SHA256} metadata: not a complete result as trackride writes it (the metadata dropped by a rewrite?)"
            )));
        }
        _ => {}
    }
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parquet_file_without_the_identity_is_not_a_sweep_file() {
        let names: Vec<String> =
            ["case", "configuration", "terrain", "speed_kmh", "error"].iter().map(|s| s.to_string()).collect();
        let kinds = column_kinds(&names).unwrap();
        let table = SweepTable {
            identity: Identity { cases: 1, shards: 1, shard: 1, spec: "ab".into() },
            run: Some("trackride test".into()),
            columns: names.into_iter().zip(kinds).collect(),
            rows: vec![Row {
                at: 1,
                cells: vec![
                    Cell::Index(0),
                    Cell::Text("c".into()),
                    Cell::Text("pasture".into()),
                    Cell::Number(5.0),
                    Cell::Empty,
                ],
            }],
            source: FileFormat::Csv,
        };
        let e = from_parquet(encode(&table, None).unwrap(), Path::new("plain.parquet")).unwrap_err().to_string();
        assert!(e.contains("plain.parquet: not a trackride sweep file"), "{e}");
        let back = from_parquet(to_parquet(&table).unwrap(), Path::new("ok.parquet")).unwrap();
        assert_eq!(back.rows, table.rows);
        // A cell of the wrong kind is an internal error, not a panic.
        let mut wrong = table.clone();
        wrong.rows[0].cells[3] = Cell::Empty;
        assert!(to_parquet(&wrong).unwrap_err().to_string().contains("speed_kmh"));
    }
}
