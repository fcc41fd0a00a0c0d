% Loads balancelab's MATLAB export with GNU Octave's load, as docs/data.md shows, and dumps
% every sample column of every trial as raw float64 (dump_check.py compares them with the
% database bit for bit).
%   octave-cli --no-gui -q octave_load.m FILE.mat OUT_DIR
args = argv();
m = load(args{1});
out = args{2};
assert(strcmp(m.export_info.format, 'balancelab-export'));
ids = [m.trials.trial_id];
for id = ids
  s = m.(sprintf('trial_%d', id));
  cols = fieldnames(s.units);
  for k = 1:numel(cols)
    f = fopen(fullfile(out, sprintf('trial_%d_%s.bin', id, cols{k})), 'w');
    fwrite(f, double(s.(cols{k})), 'double', 0, 'ieee-le');
    fclose(f);
  end
  assert(ischar(s.config_json) && s.config_json(1) == '{');
end
printf('octave: %d trials, %d events\n', numel(ids), numel(m.events));
