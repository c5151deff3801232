// eslam_brief_matcher: the BRIEF Matcher (paper Fig. 6, section 3.2) with its
// caches and AXI Interface: for each query descriptor, the nearest of the map's
// descriptors in memory, written back as 8-byte match records.
//
// Job:        start_i (while idle) latches the setup. The query descriptors
//             come from the ORB Extractor (follow_i = 1: every descriptor
//             shown on ext_desc_* until ext_done_i goes to query ext_slot_i,
//             a slot shown again holds the later one, and ext_count_i at
//             ext_done_i is the number of queries; the caller
//             starts the extractor in the same cycle) or from memory
//             (follow_i = 0: query_count_i descriptors, k at query_base_i +
//             k * query_stride_i); they are stored in the query cache
//             (MaxQueries x 256 bits). The map (map_count_i descriptors, j at
//             map_base_i + j * map_stride_i) is read in tiles of CacheSize
//             into the Descriptor Cache of eslam_match_core; tile 0 is read
//             while the extractor still runs. For each tile every query is
//             matched and its record merged with the record of the earlier
//             tiles, kept in the Result Cache (MaxQueries x 64 bits); the
//             records of the last tile go to the AXI write master: record k
//             (eslam_pkg::match_rec_t, docs/spec.md sections 9 and 10) at
//             result_base_i + 8 k, never at or beyond result_base_i +
//             result_size_i. The records equal eslam::match_descriptors for
//             any map size (tiling is exact). A stride of 32 reads a packed
//             list with long bursts; 48 with base = records + 16 reads the
//             descriptors out of feature records.
//             Errors (error_o, eslam_pkg REG_MATCH_ERROR_FLAGS_*): 0 BAD_ALIGN
//             (a base, stride or result size not a multiple of 8, or a stride
//             below 32, for a non-empty list), 1 BAD_QUERY_COUNT (memory
//             queries above MaxQueries), 2 AXI read error, 3 AXI write error,
//             4 RESULT_TRUNCATED, 5 EXTRACTION_FAILED (ext_error_i at
//             ext_done_i), 7 BAD_RANGE (result base + size above 2^32 at
//             setup, or the query or map list reaching past 2^32 when read).
//             A setup error ends the run at once with no bus
//             traffic; a read error ends it after the read master drained, with
//             no records written; a write error after the last record. With no
//             queries the run ends without bus writes (0 records).
// Latency:    Q queries against M <= CacheSize map descriptors, from memory:
//             about 4 Q + 4 M beats of reading, then Q x ceil(M / Lanes)
//             cycles of matching, then the last records' write: 1024 x 1024 at
//             8 lanes is about 141,000 cycles (docs/performance.md). Following
//             the extractor, the map is read during extraction, so matching
//             adds Q x ceil(M / Lanes) + about 30 cycles after the extractor's
//             done. Each further tile adds its read (4 x tile beats).
//             Guided from memory (docs/spec.md 9.1): the map first (5 M
//             beats), then the query records (6 Q beats), each query matched
//             once its record and geometry are in, so matching overlaps the
//             records' read; the records wait in the Result Cache until the
//             read has ended well (then a drain writes them beside the rest
//             of the matching), so a bad or failed query read writes none.
// Throughput: one run at a time; start_i while busy is ignored (the register
//             file flags it).
// Stalls:     AXI stalls on reads slow the loading, on writes the last tile's
//             matching (the core holds while the write FIFO is full).
`include "eslam_registers.svh"

module eslam_brief_matcher #(
  parameter int CacheSize  = eslam_pkg::MATCH_CACHE_SIZE,  // map descriptors per tile
  parameter int Lanes      = eslam_pkg::MATCH_LANES,       // map descriptors compared per cycle
  parameter int MaxQueries = eslam_pkg::MAX_FEATURES,      // query (and result) cache entries
  parameter int LutLanes   = 0                             // Descriptor Cache lanes in LUT RAM
) (
  input  logic        clk_i,
  input  logic        rst_ni,

  input  logic        start_i,
  input  logic        follow_i,        // 1: queries from the extractor, 0: from memory
  input  logic [31:0] map_base_i,
  input  logic [15:0] map_stride_i,
  input  logic [23:0] map_count_i,
  input  logic [31:0] query_base_i,
  input  logic [15:0] query_stride_i,
  input  logic [11:0] query_count_i,
  input  logic [31:0] result_base_i,
  input  logic [31:0] result_size_i,
  input  logic [eslam_pkg::REG_MATCH_GUIDE_BITS-1:0] guide_i,   // MATCH_GUIDE
  input  logic [31:0] window_i,        // MATCH_WINDOW: radius of level l at [8l +: 8]

  // The extractor's kept descriptors (follow_i) and the end of its run.
  input  logic        ext_desc_valid_i,
  input  logic [255:0] ext_desc_i,
  input  logic [39:0] ext_pos_i,       // its record's {level, y, x}
  input  logic [$clog2(MaxQueries)-1:0] ext_slot_i,     // its query index
  input  logic [$clog2(MaxQueries+1)-1:0] ext_count_i,  // with ext_done_i: the queries
  input  logic        ext_done_i,      // one cycle
  input  logic        ext_error_i,     // with ext_done_i: the extraction failed

  output logic        busy_o,
  output logic        done_o,          // one cycle at the end of a run
  output logic [eslam_pkg::REG_MATCH_ERROR_FLAGS_BITS-1:0] error_o,  // flags of the last run (held until the next start)
  output logic [31:0] match_count_o,   // records written by the last run
  output logic [31:0] cycles_o,        // clock cycles of the last run, start to done

  // AXI4 master (64-bit data).
  output eslam_pkg::axi_req_t axi_req_o,
  input  eslam_pkg::axi_rsp_t axi_rsp_i
);

  localparam int QW = $clog2(MaxQueries + 1);   // bits of a query count
  localparam int QA = $clog2(MaxQueries);       // bits of a query index
  localparam int TW = $clog2(CacheSize + 1);    // bits of a tile's size
  localparam int RdW = 16;                      // the read master's width / height bits
  localparam int DescBytes = eslam_pkg::DESCRIPTOR_BYTES;

  if (DescBytes != 32) begin : gen_desc_check
    $error("eslam_brief_matcher: descriptors must be 32 bytes");
  end
  if (32 * CacheSize >= (1 << RdW) || MaxQueries > CacheSize || MaxQueries < 2) begin : gen_size_check
    $error("eslam_brief_matcher: CacheSize up to 2047, MaxQueries in 2..CacheSize");
  end

  typedef enum logic [3:0] {
    StIdle,      // waiting for start_i
    StGrid,      // the guided grid's cell count (a registered product)
    StCheck,     // setup checks
    StQueries,   // query descriptors from memory into the query cache
    StStream,    // guided, from memory: query records read while matching them
    StStreamStop,  // ... the read failed or a level was bad: the core's last record
    StMapStart,  // start a tile: map descriptors into the core
    StMapLoad,
    StMapDrain,  // after a read error: fill the core's load with dummies
    StWaitExt,   // following: wait for the extractor's last descriptor
    StMatch,     // every query against the tile
    StFinish,    // the last records' writes
    StAbort,     // wait for the masters to go idle
    StDone
  } state_e;

  state_e state_d, state_q;

  // ------------------------------------------------------------ setup
  logic        follow_d, follow_q;
  logic [31:0] query_base_q, res_base_q, res_size_q;
  logic [15:0] map_stride_q, query_stride_q;
  logic [23:0] map_left_d, map_left_q; // map descriptors not yet in a tile, this one included
  logic        more_d, more_q;   // map_left_q > CacheSize: a tile after this one (a register: issue 16)
  logic [31:0] tile_addr_q;      // address of this tile's first descriptor
  logic [31:0] tile_index_d, tile_index_q; // global index of this tile's first descriptor
  logic [QW-1:0] q_count_d, q_count_q; // queries of this run
  localparam int EW = eslam_pkg::REG_MATCH_ERROR_FLAGS_BITS;
  logic [EW-1:0] err_d, err_q;
  logic [31:0] count_d, count_q;
  logic        ext_done_d, ext_done_q, ext_err_d, ext_err_q;
  // Guided mode (docs/spec.md 9.1): MATCH_GUIDE and MATCH_WINDOW at start.
  logic        guided_d, guided_q;
  logic [2:0]  cell_shift_q;
  logic [7:0]  cells_x_q, cells_y_q;
  logic [31:0] window_q;
  logic        qlevel_bad_d, qlevel_bad_q; // a query record in memory with a level above 3
  logic        stream;           // guided from memory: map first, then queries as they arrive
  logic [QW-1:0] ext_count_d, ext_count_q;   // following: the queries the extractor kept (at its done)

  logic [TW-1:0] tile_n;
  logic          last_tile;
  assign tile_n    = more_q ? TW'(CacheSize) : TW'(map_left_q);
  assign last_tile = !more_q;

  // ------------------------------------------------------------ AXI masters
  // The read master (queries, map tiles) and the write master (records) share
  // the port.
  eslam_pkg::axi_req_t rd_req, wr_req;
  eslam_pkg::axi_rsp_t rd_rsp, wr_rsp;

  eslam_axi_rw_join u_axi_join (
    .rd_req_i(rd_req), .rd_rsp_o(rd_rsp), .wr_req_i(wr_req), .wr_rsp_o(wr_rsp),
    .axi_req_o, .axi_rsp_i
  );

  // ------------------------------------------------------------ read master
  // The request (region and start) is registered: the control below asks for
  // a read a cycle before the read master sees it, so the block select below
  // is not in the read master's start checks (issue 16). rd_start_q also
  // masks the read master's old done level in the cycle it is starting.
  logic rd_start, rd_start_q, rd_busy, rd_done, rd_error, rd_range, rd_valid, rd_ready;
  logic [63:0] rd_data;
  logic [31:0] rd_base, rd_stride, rd_base_q, rd_stride_q;
  logic [RdW-1:0] rd_width, rd_height, rd_width_q, rd_height_q;
  logic [15:0] blk_stride;
  logic [QW-1:0] blk_count;  // descriptors of the block (<= CacheSize)
  logic rd_ended;            // the job the control asked for is over

  // A block of n elements (descriptors; guided: 48-byte query records, 40-byte
  // map entries): one long row for a packed list, else a row each.
  logic [5:0] blk_bytes;
  logic       blk_queries;
  always_comb begin
    // (StWaitExt: the guided queries' read after the map, StStream.)
    blk_queries = (state_q == StQueries || state_q == StCheck || state_q == StWaitExt);
    if (blk_queries) begin
      rd_base    = query_base_q;
      blk_stride = query_stride_q;
      blk_count  = q_count_q;
      blk_bytes  = guided_q ? 6'(eslam_pkg::FEATURE_RECORD_BYTES) : 6'(DescBytes);
    end else begin
      rd_base    = tile_addr_q;
      blk_stride = map_stride_q;
      blk_count  = QW'(tile_n);
      blk_bytes  = guided_q ? 6'(eslam_pkg::GUIDED_ENTRY_BYTES) : 6'(DescBytes);
    end
    if (blk_stride == 16'(blk_bytes)) begin
      // n x 32, 40 or 48 as shifts and one add.
      if (!guided_q) begin
        rd_width = RdW'(blk_count) << 5;
      end else if (blk_queries) begin
        rd_width = (RdW'(blk_count) << 5) + (RdW'(blk_count) << 4);
      end else begin
        rd_width = (RdW'(blk_count) << 5) + (RdW'(blk_count) << 3);
      end
      rd_height = RdW'(1);
    end else begin
      rd_width  = RdW'(blk_bytes);
      rd_height = RdW'(blk_count);
    end
    rd_stride = 32'(blk_stride);
  end

  `ESLAM_FF(rd_start_q, rd_start, 1'b0)

  // No reset needed: read only with rd_start_q, a cycle after being written.
  always_ff @(posedge clk_i) begin
    if (rd_start) begin
      rd_base_q   <= rd_base;
      rd_stride_q <= rd_stride;
      rd_width_q  <= rd_width;
      rd_height_q <= rd_height;
    end
  end

  assign rd_ended = rd_done && !rd_start_q;

  eslam_axi_read_master #(.MaxBursts(8), .FifoDepth(64), .CoordW(RdW), .OutBytes(8)) u_axi_read (
    .clk_i, .rst_ni, .start_i(rd_start_q), .base_i(rd_base_q), .stride_i(rd_stride_q),
    .width_i(rd_width_q), .height_i(rd_height_q),
    .busy_o(rd_busy), .done_o(rd_done), .error_o(rd_error), .range_o(rd_range),
    .out_valid_o(rd_valid), .out_ready_i(rd_ready), .out_data_o(rd_data),
    .axi_req_o(rd_req), .axi_rsp_i(rd_rsp)
  );

  // ------------------------------------------------------------ query cache
  // Four banks of 64 bits: a descriptor from memory arrives a word a cycle,
  // one from the extractor all at once.
  logic [63:0]   qc0_q [MaxQueries];
  logic [63:0]   qc1_q [MaxQueries];
  logic [63:0]   qc2_q [MaxQueries];
  logic [63:0]   qc3_q [MaxQueries];
  logic [3:0]    qc_we;
  logic [QA-1:0] qc_waddr;
  logic [255:0]  qc_wdata;
  logic [QW+1:0] qword_d, qword_q; // words of query descriptors received from memory
  logic [QW-1:0] qrec_d, qrec_q; // guided: query records received from memory ...
  logic [2:0]    qsub_d, qsub_q; // ... and the words of the current one (0..5)
  logic          rd_take;
  logic          q_rd;           // the read master's words are query words
  logic          pos_valid;      // a query's position (x, y, level) for the query geometry
  logic [39:0]   pos;
  logic [QA-1:0] pos_idx;

  assign rd_take = rd_valid && rd_ready;
  assign q_rd    = (state_q == StQueries || state_q == StStream);
  assign stream  = guided_q && !follow_q;

  always_comb begin
    qc_we     = 4'b0000;
    qc_waddr  = '0;
    qc_wdata  = ext_desc_i;
    pos_valid = 1'b0;
    pos       = ext_pos_i;
    pos_idx   = ext_slot_i;
    if (follow_q) begin
      qc_waddr = ext_slot_i;
      if (ext_desc_valid_i && !ext_done_q && busy_o) begin
        qc_we     = 4'b1111;
        pos_valid = guided_q;
      end
    end else if (guided_q) begin
      // A feature record: word 0 {.., level, y, x}, word 1 the score, words
      // 2..5 the descriptor.
      qc_waddr  = QA'(qrec_q);
      qc_wdata  = {4{rd_data}};
      pos       = rd_data[39:0];
      pos_idx   = QA'(qrec_q);
      if (q_rd && rd_take) begin
        pos_valid = (qsub_q == 3'd0);
        unique case (qsub_q)
          3'd2:    qc_we = 4'b0001;
          3'd3:    qc_we = 4'b0010;
          3'd4:    qc_we = 4'b0100;
          3'd5:    qc_we = 4'b1000;
          default: qc_we = 4'b0000;
        endcase
      end
    end else begin
      qc_waddr = QA'(qword_q >> 2);
      qc_wdata = {4{rd_data}};
      if (state_q == StQueries && rd_take) begin
        qc_we = 4'b0001 << qword_q[1:0];
      end
    end
  end

  // Query geometry (guided): the level-0 position and level of every query,
  // written 7 cycles after its position arrives; l0_cnt_q counts them.
  logic          l0_valid, l0_busy;
  logic [QW-1:0] l0_cnt_d, l0_cnt_q;
  logic [16:0]   l0_x, l0_y;
  logic [1:0]    l0_level;
  logic [QA-1:0] l0_idx;
  logic [35:0]   qg_q [MaxQueries];   // {level, y0, x0}

  eslam_level0_pos #(.TagW(QA)) u_level0 (
    .clk_i, .rst_ni,
    .in_valid_i(pos_valid), .x_i(pos[15:0]), .y_i(pos[31:16]), .level_i(pos[33:32]),
    .tag_i(pos_idx),
    .out_valid_o(l0_valid), .x0_o(l0_x), .y0_o(l0_y), .level_o(l0_level), .tag_o(l0_idx),
    .busy_o(l0_busy)
  );

  always_ff @(posedge clk_i) begin
    if (l0_valid) qg_q[l0_idx] <= {l0_level, l0_y, l0_x};
  end

  logic unused_pos;
  assign unused_pos = ^pos[39:34];   // a level above 3 is refused (qlevel_bad_q), not converted

  always_ff @(posedge clk_i) begin
    if (qc_we[0]) qc0_q[qc_waddr] <= qc_wdata[63:0];
    if (qc_we[1]) qc1_q[qc_waddr] <= qc_wdata[127:64];
    if (qc_we[2]) qc2_q[qc_waddr] <= qc_wdata[191:128];
    if (qc_we[3]) qc3_q[qc_waddr] <= qc_wdata[255:192];
  end

  // ------------------------------------------------------------ map assembly
  logic [255:0] asm_q;
  logic [47:0]  asm_geom_q;    // guided: the entry's word 4, {level_hi, level_lo, v, u}
  logic [2:0]   asm_cnt_d, asm_cnt_q;
  logic         asm_full_d, asm_full_q;
  logic         core_load, map_valid, map_ready, map_take;
  logic [255:0] map_desc;

  assign map_valid = (state_q == StMapDrain) || asm_full_q;
  assign map_desc  = asm_q;
  assign map_take  = map_valid && map_ready;
  always_comb begin
    unique case (state_q)
      StQueries: rd_ready = 1'b1;
      StStream:  rd_ready = 1'b1;
      StMapLoad: rd_ready = !asm_full_q || map_take;
      default:   rd_ready = 1'b0;
    endcase
  end

  // A map word read in; the entry's last word fills the assembly, which
  // empties when the core takes it. StMapStart begins a tile empty.
  always_comb begin
    logic word_in, last_word;
    word_in    = state_q == StMapLoad && rd_take;
    last_word  = asm_cnt_q == (guided_q ? 3'd4 : 3'd3);
    asm_cnt_d  = asm_cnt_q;
    asm_full_d = asm_full_q && !map_take;
    if (word_in) begin
      asm_cnt_d = last_word ? 3'd0 : asm_cnt_q + 3'd1;
      if (last_word) asm_full_d = 1'b1;
    end
    if (state_q == StMapStart) begin
      asm_cnt_d  = 3'd0;
      asm_full_d = 1'b0;
    end
  end

  `ESLAM_FF({asm_cnt_q, asm_full_q}, {asm_cnt_d, asm_full_d}, '0)

  always_ff @(posedge clk_i) begin
    // Word by word with constant selects (an index computed from the count
    // made a shifter in front of the register: issue 16).
    for (int k = 0; k < 4; k++) begin
      if (state_q == StMapLoad && rd_take && asm_cnt_q == 3'(k)) begin
        asm_q[64*k +: 64] <= rd_data;
      end
    end
    if (state_q == StMapLoad && rd_take && asm_cnt_q == 3'd4) begin
      asm_geom_q <= rd_data[47:0];
    end
  end

  // ------------------------------------------------------------ core
  logic          q_valid, q_ready, q_take, out_valid, out_ready, out_take, core_idle;
  logic [255:0]  q_desc;
  eslam_pkg::match_rec_t q_prev, out_rec;

  logic core_map_bad;   // guided: the loaded map was refused
  logic [35:0] qg_rd_q;  // the fetched query's geometry
  eslam_match_core #(.CacheSize(CacheSize), .Lanes(Lanes), .LutLanes(LutLanes)) u_core (
    .clk_i, .rst_ni,
    .load_i(core_load), .map_count_i(tile_n),
    .map_valid_i(map_valid), .map_ready_o(map_ready), .map_desc_i(map_desc),
    .map_geom_i(asm_geom_q), .guided_i(guided_q), .cell_shift_i(cell_shift_q),
    .cells_x_i(cells_x_q), .cells_y_i(cells_y_q),
    .map_bad_o(core_map_bad),
    .q_valid_i(q_valid), .q_ready_o(q_ready), .q_desc_i(q_desc),
    .q_base_i(tile_index_q), .q_merge_i(tile_index_q != 32'd0), .q_prev_i(q_prev),
    .q_x0_i(qg_rd_q[16:0]), .q_y0_i(qg_rd_q[33:17]), .q_level_i(qg_rd_q[35:34]),
    .q_radius_i(window_q[8*qg_rd_q[35:34] +: 8]),
    .out_valid_o(out_valid), .out_ready_i(out_ready), .out_rec_o(out_rec),
    .idle_o(core_idle)
  );

  // Query fetch: the query cache and the Result Cache are read together; the
  // registered read ports hold the query until the core takes it. Streaming
  // (guided from memory), a query is fetched once its record is in and its
  // geometry written (avail_q: the compare for the index after a fetch is
  // made beside the one without, and a register picks one), and every record
  // goes to the Result Cache: the drain below writes them out once the
  // queries' read has ended well, so a bad or failed query read still leaves
  // no record (docs/spec.md 9.1).
  logic          fetch, qv_d, qv_q, avail_d, avail_q, avail_now, avail_next;
  logic [QW-1:0] fetch_idx_d, fetch_idx_q, out_idx_d, out_idx_q, fetch_idx_inc;
  logic [63:0]   qd0_q, qd1_q, qd2_q, qd3_q, rc_rd_q;
  logic [63:0]   rc_q [MaxQueries];
  logic          drain_go, dv_d, dv_q, rc_re;
  logic [QW-1:0] drain_idx_d, drain_idx_q;
  logic [QA-1:0] rc_raddr;

  assign q_take = q_valid && q_ready;
  assign fetch  = (state_q == StMatch || (state_q == StStream && !qlevel_bad_q)) &&
                  (fetch_idx_q != q_count_q) && (!stream || avail_q) && (!qv_q || q_take);
  assign q_valid = qv_q;
  assign q_desc  = {qd3_q, qd2_q, qd1_q, qd0_q};
  assign q_prev  = rc_rd_q;
  assign fetch_idx_inc = fetch_idx_q + QW'(1);
  assign avail_now  = (fetch_idx_q < qrec_q) && (fetch_idx_q < l0_cnt_q);
  assign avail_next = (fetch_idx_inc < qrec_q) && (fetch_idx_inc < l0_cnt_q);

  // The drain (streaming): Result Cache record drain_idx_q into dv_q, the
  // write master's input, while records are there and the last one is taken.
  assign drain_go = stream && (state_q == StMatch) && (drain_idx_q != out_idx_q) &&
                    (!dv_q || wr_ready);
  assign rc_re    = stream ? drain_go : fetch;
  assign rc_raddr = stream ? QA'(drain_idx_q) : QA'(fetch_idx_q);

  always_ff @(posedge clk_i) begin
    if (fetch) begin
      qd0_q  <= qc0_q[QA'(fetch_idx_q)];
      qd1_q  <= qc1_q[QA'(fetch_idx_q)];
      qd2_q  <= qc2_q[QA'(fetch_idx_q)];
      qd3_q  <= qc3_q[QA'(fetch_idx_q)];
      qg_rd_q <= qg_q[QA'(fetch_idx_q)];
    end
    if (rc_re) rc_rd_q <= rc_q[rc_raddr];
    if (out_take && (!last_tile || stream)) begin
      rc_q[QA'(out_idx_q)] <= out_rec;
    end
  end

  // ------------------------------------------------------------ write master
  logic wr_start, wr_busy, wr_done, wr_error, wr_overflow, wr_valid, wr_ready, wr_last;
  logic [31:0] wr_words;

  logic [63:0] wr_data;
  assign wr_valid  = stream ? (state_q == StMatch && dv_q) : (state_q == StMatch && last_tile && out_valid);
  assign wr_data   = stream ? rc_rd_q : out_rec;
  // Streaming, the record in dv_q is drain_idx_q - 1.
  assign wr_last   = stream ? (drain_idx_q == q_count_q) : (out_idx_q == q_count_q - QW'(1));
  assign out_ready = ((state_q == StMatch) && (!last_tile || stream || wr_ready)) ||
                     state_q == StStream || state_q == StStreamStop;
  assign out_take  = out_valid && out_ready;

  eslam_axi_write_master u_axi_write (
    .clk_i, .rst_ni, .start_i(wr_start), .base_i(res_base_q), .size_i(res_size_q),
    .busy_o(wr_busy), .done_o(wr_done), .error_o(wr_error), .overflow_o(wr_overflow),
    .words_written_o(wr_words),
    .in_valid_i(wr_valid), .in_ready_o(wr_ready), .in_data_i(wr_data), .in_last_i(wr_last),
    .axi_req_o(wr_req), .axi_rsp_i(wr_rsp)
  );

  // ------------------------------------------------------------ control
  logic setup_bad_align, setup_bad_count, setup_bad_range, setup_bad_grid, setup_bad_map;
  logic        setup_guided;
  logic [2:0]  setup_shift;
  logic [7:0]  setup_cx, setup_cy;
  logic [15:0] map_elem, query_elem;   // bytes of a map entry and of a query in memory
  assign setup_guided = guide_i[eslam_pkg::REG_MATCH_GUIDE_GUIDED_LSB];
  assign setup_shift  = guide_i[eslam_pkg::REG_MATCH_GUIDE_CELL_SHIFT_LSB +: 3];
  assign setup_cx     = guide_i[eslam_pkg::REG_MATCH_GUIDE_CELLS_X_LSB +: 8];
  assign setup_cy     = guide_i[eslam_pkg::REG_MATCH_GUIDE_CELLS_Y_LSB +: 8];
  assign map_elem     = setup_guided ? 16'(eslam_pkg::GUIDED_ENTRY_BYTES) : 16'(DescBytes);
  assign query_elem   = setup_guided ? 16'(eslam_pkg::FEATURE_RECORD_BYTES) : 16'(DescBytes);
  logic [QW-1:0] run_queries;   // the queries known when matching starts
  // The grid's cells: a product of the register file's MATCH_GUIDE fields
  // (registers) into a register every cycle, so in StGrid it is the product
  // of the job's grid (the value at the start); its comparison with
  // MATCH_MAX_CELLS is registered there and ready in StCheck. (The product
  // and the comparison in one cycle, into the state, was the design's
  // longest path.)
  logic [15:0]   grid_cells_q;
  logic          grid_too_big_q;
  always_ff @(posedge clk_i) begin
    grid_cells_q <= 16'(setup_cx) * 16'(setup_cy);
    if (state_q == StGrid) begin
      grid_too_big_q <= guided_q && (grid_cells_q > 16'(eslam_pkg::MATCH_MAX_CELLS));
    end
  end

  assign run_queries = follow_q ? ext_count_q : q_count_q;

  always_comb begin
    setup_bad_align = (result_base_i[2:0] != 3'd0) || (result_size_i[2:0] != 3'd0);
    if (map_count_i != 24'd0 &&
        (map_base_i[2:0] != 3'd0 || map_stride_i[2:0] != 3'd0 || map_stride_i < map_elem)) begin
      setup_bad_align = 1'b1;
    end
    if (!follow_i && query_count_i != 12'd0 &&
        (query_base_i[2:0] != 3'd0 || query_stride_i[2:0] != 3'd0 ||
         query_stride_i < query_elem)) begin
      setup_bad_align = 1'b1;
    end
    setup_bad_count = !follow_i && (query_count_i > 12'(MaxQueries));
    setup_bad_range = eslam_pkg::past_top(result_base_i, result_size_i);
    // Guided: the grid (checked here, the core trusts it) and one tile.
    // (CELLS_X * CELLS_Y above MATCH_MAX_CELLS: grid_too_big_q, in StCheck.)
    setup_bad_grid  = setup_guided &&
                      (setup_shift < 3'd3 || setup_cx == 8'd0 || setup_cy == 8'd0);
    setup_bad_map   = setup_guided && (map_count_i > 24'(CacheSize));
  end

  always_comb begin
    state_d   = state_q;
    rd_start  = 1'b0;
    wr_start  = 1'b0;
    core_load = 1'b0;
    unique case (state_q)
      StIdle:  if (start_i) state_d = StGrid;
      StGrid:  state_d = StCheck;
      StCheck: begin
        if (err_q != '0 || grid_too_big_q) begin
          state_d = StDone;
        end else if (!follow_q && q_count_q == '0) begin
          state_d = StDone;
        end else if (follow_q || guided_q) begin
          state_d = StMapStart;   // guided from memory: the map first (StStream)
        end else begin
          rd_start = 1'b1;
          state_d  = StQueries;
        end
      end
      StQueries: begin
        if (rd_ended) state_d = rd_error ? StAbort : StMapStart;
      end
      StMapStart: begin
        if (core_idle) begin
          core_load = 1'b1;
          if (tile_n == '0) begin
            state_d = StMapLoad;
          end else begin
            rd_start = 1'b1;
            state_d  = StMapLoad;
          end
        end
      end
      StMapLoad: begin
        // An empty tile never started the reader: its done level is old.
        if (tile_n == '0 || rd_ended) begin
          if (tile_n != '0 && rd_error) begin
            state_d = StMapDrain;
          end else if (core_idle) begin
            state_d = StWaitExt;
          end
        end
      end
      StMapDrain: if (core_idle) state_d = StAbort;
      StWaitExt: begin
        // Guided: the last query's geometry written first.
        if ((!follow_q || ext_done_q) && !l0_busy) begin
          if ((follow_q && ext_err_q) || (guided_q && core_map_bad)) begin
            state_d = StDone;
          end else if (run_queries == '0) begin
            state_d = StDone;
          end else if (stream) begin
            rd_start = 1'b1;
            state_d  = StStream;
          end else begin
            if (last_tile) wr_start = 1'b1;
            state_d = StMatch;
          end
        end
      end
      StStream: begin
        // The records wait in the Result Cache until the read has ended well.
        if (rd_ended) begin
          if (rd_error || qlevel_bad_q) begin
            state_d = StStreamStop;
          end else begin
            wr_start = 1'b1;
            state_d  = StMatch;
          end
        end
      end
      StStreamStop: if (out_idx_q == fetch_idx_q && !qv_q) state_d = StAbort;
      StMatch: begin
        if (stream ? (wr_valid && wr_ready && wr_last)
                   : (out_take && out_idx_q == q_count_q - QW'(1))) begin
          state_d = last_tile ? StFinish : StMapStart;
        end
      end
      StFinish: if (wr_done) state_d = StDone;
      StAbort:  if (!rd_busy && !wr_busy) state_d = StDone;
      StDone:   state_d = StIdle;
      default:  state_d = StIdle;
    endcase
  end

  always_comb begin
    follow_d     = follow_q;
    err_d        = err_q;
    guided_d     = guided_q;
    qlevel_bad_d = qlevel_bad_q;
    qrec_d       = qrec_q;
    qsub_d       = qsub_q;
    count_d      = count_q;
    ext_done_d   = ext_done_q;
    ext_err_d    = ext_err_q;
    ext_count_d  = ext_count_q;
    qword_d      = qword_q;
    qv_d         = qv_q;
    avail_d      = avail_q;
    fetch_idx_d  = fetch_idx_q;
    out_idx_d    = out_idx_q;
    dv_d         = dv_q;
    drain_idx_d  = drain_idx_q;
    l0_cnt_d     = l0_cnt_q;
    q_count_d    = q_count_q;
    map_left_d   = map_left_q;
    more_d       = more_q;
    tile_index_d = tile_index_q;

    // The extractor's descriptors and end, while following.
    if (busy_o && follow_q && ext_done_i && !ext_done_q) begin
      ext_done_d  = 1'b1;
      ext_err_d   = ext_error_i;
      ext_count_d = ext_error_i ? '0 : ext_count_i;
    end
    if (l0_valid) l0_cnt_d = l0_cnt_q + QW'(1);
    if (q_rd && rd_take) begin
      qword_d = qword_q + (QW+2)'(1);
      if (qsub_q == 3'd5) begin
        qsub_d = 3'd0;
        qrec_d = qrec_q + QW'(1);
      end else begin
        qsub_d = qsub_q + 3'd1;
      end
      // A record's level byte above 3 (guided: no records).
      if (guided_q && qsub_q == 3'd0 && rd_data[39:32] > 8'd3) begin
        qlevel_bad_d = 1'b1;
        err_d[eslam_pkg::REG_MATCH_ERROR_FLAGS_BAD_QUERY_LEVEL_LSB] = 1'b1;
      end
    end

    // Query issue and record count.
    if (fetch) begin
      qv_d        = 1'b1;
      fetch_idx_d = fetch_idx_inc;
    end else if (q_take) begin
      qv_d = 1'b0;
    end
    avail_d = fetch ? avail_next : avail_now;
    if (out_take) out_idx_d = out_idx_q + QW'(1);
    if (drain_go) begin
      dv_d        = 1'b1;
      drain_idx_d = drain_idx_q + QW'(1);
    end else if (wr_valid && wr_ready) begin
      dv_d = 1'b0;
    end

    unique case (state_q)
      StIdle: begin
        if (start_i) begin
          follow_d     = follow_i;
          guided_d     = setup_guided;
          qlevel_bad_d = 1'b0;
          qrec_d       = '0;
          qsub_d       = '0;
          err_d        = '0;
          err_d[eslam_pkg::REG_MATCH_ERROR_FLAGS_BAD_ALIGN_LSB]       = setup_bad_align;
          err_d[eslam_pkg::REG_MATCH_ERROR_FLAGS_BAD_QUERY_COUNT_LSB] = setup_bad_count;
          err_d[eslam_pkg::REG_MATCH_ERROR_FLAGS_BAD_RANGE_LSB]       = setup_bad_range;
          err_d[eslam_pkg::REG_MATCH_ERROR_FLAGS_BAD_GRID_LSB]        = setup_bad_grid;
          err_d[eslam_pkg::REG_MATCH_ERROR_FLAGS_BAD_MAP_LSB]         = setup_bad_map;
          count_d      = 32'd0;
          ext_done_d   = 1'b0;
          ext_err_d    = 1'b0;
          ext_count_d  = '0;
          l0_cnt_d     = '0;
          qword_d      = '0;
          q_count_d    = follow_i ? '0 : QW'(query_count_i);
          map_left_d   = map_count_i;
          more_d       = map_count_i > 24'(CacheSize);
          tile_index_d = 32'd0;
        end
      end
      StCheck: begin
        if (grid_too_big_q) err_d[eslam_pkg::REG_MATCH_ERROR_FLAGS_BAD_GRID_LSB] = 1'b1;
      end
      StQueries, StStream, StMapLoad: begin
        // The read of the queries or of a map tile (one with entries) failed.
        if (rd_ended && rd_error && (state_q != StMapLoad || tile_n != '0)) begin
          if (rd_range) err_d[7] = 1'b1;
          else          err_d[2] = 1'b1;
        end
      end
      StWaitExt: begin
        if ((!follow_q || ext_done_q) && !l0_busy) begin
          if (follow_q && ext_err_q) err_d[5] = 1'b1;
          if (guided_q && core_map_bad) err_d[eslam_pkg::REG_MATCH_ERROR_FLAGS_BAD_MAP_LSB] = 1'b1;
          q_count_d   = run_queries;
          fetch_idx_d = '0;
          out_idx_d   = '0;
          qv_d        = 1'b0;
          drain_idx_d = '0;
          dv_d        = 1'b0;
        end
      end
      StMatch: begin
        if (out_take && out_idx_q == q_count_q - QW'(1) && !last_tile) begin
          map_left_d   = map_left_q - 24'(CacheSize);
          more_d       = map_left_q > 24'(2 * CacheSize);
          tile_index_d = tile_index_q + 32'(CacheSize);
        end
      end
      StFinish: begin
        if (wr_done) begin
          count_d = wr_words;
          if (wr_error)    err_d[3] = 1'b1;
          if (wr_overflow) err_d[4] = 1'b1;
        end
      end
      default: ;
    endcase
  end

  // The run: its state, setup and errors; the queries read from memory or
  // taken from the extractor; their issue and the records' drain; the tiles.
  `ESLAM_FF(state_q, state_d, StIdle)
  `ESLAM_FF({follow_q, guided_q, qlevel_bad_q}, {follow_d, guided_d, qlevel_bad_d}, 3'b000)
  `ESLAM_FF({err_q, count_q}, {err_d, count_d}, '0)
  `ESLAM_FF({ext_done_q, ext_err_q}, {ext_done_d, ext_err_d}, 2'b00)
  `ESLAM_FF({qrec_q, qsub_q, qword_q, ext_count_q, l0_cnt_q, q_count_q},
            {qrec_d, qsub_d, qword_d, ext_count_d, l0_cnt_d, q_count_d}, '0)
  `ESLAM_FF({qv_q, avail_q, fetch_idx_q, out_idx_q}, {qv_d, avail_d, fetch_idx_d, out_idx_d}, '0)
  `ESLAM_FF({dv_q, drain_idx_q}, {dv_d, drain_idx_d}, '0)
  `ESLAM_FF({map_left_q, more_q, tile_index_q}, {map_left_d, more_d, tile_index_d}, '0)

  // Setup and tile addresses (no reset needed: written at start).
  always_ff @(posedge clk_i) begin
    if (state_q == StIdle && start_i) begin
      map_stride_q   <= map_stride_i;
      query_base_q   <= query_base_i;
      query_stride_q <= query_stride_i;
      res_base_q     <= result_base_i;
      res_size_q     <= result_size_i;
      tile_addr_q    <= map_base_i;
      cell_shift_q   <= setup_shift;
      cells_x_q      <= setup_cx;
      cells_y_q      <= setup_cy;
      window_q       <= window_i;
    end else if (state_q == StMatch && out_take && out_idx_q == q_count_q - QW'(1) && !last_tile) begin
      tile_addr_q <= tile_addr_q + 32'(map_stride_q) * 32'(CacheSize);
    end
  end

  eslam_run_cycles u_run (
    .clk_i, .rst_ni, .start_i, .idle_i(state_q == StIdle), .done_i(state_q == StDone),
    .busy_o, .done_o, .cycles_o
  );

  assign error_o       = err_q;
  assign match_count_o = count_q;

`ifndef SYNTHESIS
  a_more_register: assert property (@(posedge clk_i) disable iff (!rst_ni)
      more_q == (map_left_q > 24'(CacheSize)));
  a_out_in_order: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_take |-> out_idx_q < q_count_q);
`endif

endmodule
